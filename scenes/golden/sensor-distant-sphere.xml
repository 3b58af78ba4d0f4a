<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `distant` with a to_world and no target: its rays cross the disk of the scene's
  bounding sphere uniformly, so the value mixes the lit objects (over the fraction of the
  disk they cover) with the constant environment the other rays see. A second distant
  sensor follows with a point target: Mitsuba renders the first sensor, and so does spektral.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="distant">
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="-0.3, -1, -0.2" up="0, 0, 1"/>
        </transform>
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
    <sensor type="distant">
        <vector name="direction" x="0" y="-1" z="0"/>
        <point name="target" x="0" y="0" z="0"/>
        <film type="hdrfilm">
            <integer name="width" value="1"/>
            <integer name="height" value="1"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" x="-0.5" y="0" z="0.2"/>
        <float name="radius" value="0.7"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.2"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate y="1" angle="30"/>
            <translate x="0.9" y="-0.2" z="-0.3"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.4, 0.8"/></bsdf>
    </shape>
    <emitter type="directional">
        <vector name="direction" x="0.5" y="-1" z="-0.5"/>
        <rgb name="irradiance" value="3, 3, 3"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.2, 0.1"/>
    </emitter>
</scene>
