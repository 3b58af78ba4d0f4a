<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `radiancemeter`, placed by origin and direction, looks at a lit diffuse sphere
  (one pixel: the radiance along one ray). A spherical area light and a dim constant
  environment light the sphere.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="radiancemeter">
        <point name="origin" x="0.3" y="0.5" z="4"/>
        <vector name="direction" x="-0.05" y="-0.1" z="-1"/>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="1"/>
            <integer name="height" value="1"/>
            <rfilter type="box"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="sphere">
        <float name="radius" value="1"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2" y="3" z="2"/>
        <float name="radius" value="0.5"/>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.1, 0.15, 0.2"/>
    </emitter>
</scene>
