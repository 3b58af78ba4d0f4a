<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the hair BSDF (Chiang et al. 2016) on thick B-spline fibres (hair/fibres.txt,
  three bowed strands a few pixels wide, so the offset across each fibre is resolved).
  In front, pigmented hair (eumelanin and pheomelanin, the default roughnesses, tilt and
  index); behind, rotated, hair given by sigma_a with a scale, other roughnesses, a larger
  tilt and a named index. A rectangular area light above and behind (the TT lobe lights the
  fibres through), a dim constant environment, a diffuse floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0.2, 0.4, 2.6" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.7"/>
            <rotate x="1" angle="110"/>
            <translate x="0.4" y="1.6" z="-1.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.7"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4, 0.4, 0.45"/></bsdf>
    </shape>

    <shape type="bsplinecurve">
        <string name="filename" value="hair/fibres.txt"/>
        <transform name="to_world">
            <translate z="0.4"/>
        </transform>
        <bsdf type="hair">
            <float name="eumelanin" value="0.3"/>
            <float name="pheomelanin" value="0.9"/>
        </bsdf>
    </shape>

    <shape type="bsplinecurve">
        <string name="filename" value="hair/fibres.txt"/>
        <transform name="to_world">
            <rotate z="1" angle="35"/>
            <rotate y="1" angle="25"/>
            <translate y="0.05" z="-0.4"/>
        </transform>
        <bsdf type="hair">
            <rgb name="sigma_a" value="0.7, 0.35, 0.1"/>
            <float name="scale" value="2"/>
            <float name="longitudinal_roughness" value="0.2"/>
            <float name="azimuthal_roughness" value="0.6"/>
            <float name="scale_tilt" value="5"/>
            <string name="int_ior" value="bk7"/>
        </bsdf>
    </shape>
</scene>
