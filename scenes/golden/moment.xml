<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the moment integrator around a named path integrator ("pt"): the film's R, G, B,
  then pt.X/Y/Z (each pixel's filtered mean of the samples' X, Y, Z) and m2_pt.X/Y/Z (of
  their squares), as Mitsuba writes them. A lit sphere, a floor and a small bright light
  seen directly (where the second moment is large).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="moment">
        <integrator type="path" name="pt">
            <integer name="max_depth" value="4"/>
        </integrator>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="40"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.55, 0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="1.6" z="-0.8"/>
        <float name="radius" value="0.15"/>
        <emitter type="area"><rgb name="radiance" value="20, 18, 14"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2, 0.25, 0.3"/></emitter>
</scene>
