<?xml version="1.0" encoding="utf-8"?>
<!--
  A bright Cornell-style box (albedo 0.85: light survives many bounces, so a path-depth
  limit shows) lit by a small warm ceiling light, with a glass sphere (caustics through smooth
  glass) and a diffuse cube; 48 x 48 pixels. Included by the integrator-* golden scenes,
  which differ only in their integrator.
-->
<scene version="3.0.0">
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.6" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="48"/>
            <rfilter type="box"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="wall"><rgb name="reflectance" value="0.85, 0.85, 0.8"/></bsdf>
    <bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.8, 0.25, 0.2"/></bsdf>
    <bsdf type="diffuse" id="blue"><rgb name="reflectance" value="0.2, 0.35, 0.8"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate x="1" angle="90"/><translate y="1"/></transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><translate z="-1"/></transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate y="1" angle="90"/><translate x="-1"/></transform>
        <ref id="red"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate y="1" angle="-90"/><translate x="1"/></transform>
        <ref id="blue"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="-0.62" z="0.2"/>
        <float name="radius" value="0.38"/>
        <bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate y="1" angle="25"/>
            <translate x="0.4" y="-0.7" z="-0.3"/>
        </transform>
        <ref id="wall"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.25" y="0.25"/>
            <rotate x="1" angle="90"/>
            <translate y="0.99"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="18, 14, 10"/>
        </emitter>
    </shape>
</scene>
