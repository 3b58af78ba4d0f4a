<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `distant` looking straight down (direction 0,0,-1 in a z-up scene) at a target
  rectangle, a nested shape that is not part of the scene: the radiance leaving the
  lit floor upward, averaged over the target's area, a sphere's top and shadow within it.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="distant">
        <vector name="direction" x="0" y="0" z="-1"/>
        <shape type="rectangle" name="target">
            <transform name="to_world">
                <scale value="0.8"/>
                <translate x="0.3"/>
            </transform>
        </shape>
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

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="0.2" z="0.4"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.3"/></bsdf>
    </shape>
    <emitter type="directional">
        <vector name="direction" x="-1" y="-0.5" z="-2"/>
        <rgb name="irradiance" value="3, 2.8, 2.5"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.1, 0.1, 0.15"/>
    </emitter>
</scene>
