<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden (polarized, `stokes` integrator): polarizers and retarders on shapes other than
  rectangles, whose axes follow the shading frame's first axis (∂p/∂u made perpendicular
  to the normal, as Mitsuba's frame). In front of a large area light, a rectangle polarizer
  (θ = 45°) polarizes the light over the lower half; before it, a polarizer on a sphere
  (the light crosses it twice: its axis runs along the parallels), one on a disk (∂p/∂u is
  radial: the pattern turns around the centre), a quarter-wave retarder on an OBJ
  icosahedron (per-face ∂p/∂u from its texture coordinates) and a retarder on a cylinder.
  S1 and S2 show each axis; S3 where a retarder meets the polarized half.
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

    <shape type="sphere">
        <point name="center" x="-0.9" y="0.7" z="0.5"/>
        <float name="radius" value="0.55"/>
        <bsdf type="polarizer">
            <float name="theta" value="0"/>
        </bsdf>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.55"/>
            <rotate y="1" angle="15"/>
            <translate x="0.8" y="0.7" z="0.5"/>
        </transform>
        <bsdf type="polarizer">
            <float name="theta" value="20"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="meshes/icosahedron.obj"/>
        <transform name="to_world">
            <scale value="0.55"/>
            <rotate x="1" angle="30"/>
            <translate x="-0.8" y="-0.7" z="0.5"/>
        </transform>
        <bsdf type="retarder">
            <float name="theta" value="10"/>
            <float name="delta" value="90"/>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <float name="radius" value="0.35"/>
        <point name="p0" x="0.5" y="-1.1" z="0.5"/>
        <point name="p1" x="1.1" y="-0.3" z="0.5"/>
        <bsdf type="retarder">
            <float name="theta" value="-25"/>
            <float name="delta" value="60"/>
        </bsdf>
    </shape>
    <!-- the polarizer over the lower half -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="1.2"/>
            <translate y="-1.2" z="-0.3"/>
        </transform>
        <bsdf type="polarizer">
            <float name="theta" value="45"/>
        </bsdf>
    </shape>
    <!-- the light behind -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate z="-0.8"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
</scene>
