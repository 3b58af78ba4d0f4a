<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden (polarized, `stokes` integrator): crossed linear polarizers (θ = 0° in front,
  90° behind) with a retarder (θ = 30°, δ = 70°) between them over the middle, a
  quarter-wave plate (θ = 45°) in front of the left part, the whole stack turned by 20°
  about the view axis, in front of a large area light. Where the polarizers overlap alone
  they block everything head-on and leak up to 0.3% off the normal (tilted sheets: θ turns
  the absorbing axis within the sheet); through the retarder light comes back, linearly
  polarized along the front polarizer (S1 and S2, from the 20° turn); the quarter-wave plate
  makes it elliptical (S3). Covers polarizer, retarder, rotations of the Stokes frame, and
  (at the sheet edges) the filter's discretised tail.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="stokes">
        <integrator type="path"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <!-- quarter-wave plate over the left part -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.6" y="1.2"/>
            <translate x="-0.7" z="1.5"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="retarder">
            <float name="theta" value="45"/>
            <float name="delta" value="90"/>
        </bsdf>
    </shape>
    <!-- front polarizer -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <translate z="1"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="polarizer">
            <float name="theta" value="0"/>
        </bsdf>
    </shape>
    <!-- retarder between -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.7"/>
            <translate z="0.5"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="retarder">
            <float name="theta" value="30"/>
            <float name="delta" value="70"/>
        </bsdf>
    </shape>
    <!-- back polarizer, crossed -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="polarizer">
            <spectrum name="theta" value="90"/>
        </bsdf>
    </shape>
    <!-- the light behind -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate z="-0.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
</scene>
