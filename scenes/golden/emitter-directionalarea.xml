<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `directionalarea`, Mitsuba's area light that emits only along its shape's normal.
  No path traced from the camera meets that direction (Mitsuba's eval and direction
  sampling give 0), so with `path` it lights nothing: the floor under it is lit only by the
  ordinary area light, the emitting rectangle looks black (an emitter's default BSDF), and
  the mirror sphere shows it black too. Only Mitsuba's particle tracer renders its light.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 2, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="32"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate x="1" angle="70"/>
            <translate x="-0.9" y="0.8" z="0"/>
        </transform>
        <emitter type="directionalarea">
            <rgb name="radiance" value="10, 8, 6"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.8" y="-0.4" z="0.3"/>
        <float name="radius" value="0.6"/>
        <bsdf type="conductor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="2.5" z="-1"/>
        <float name="radius" value="0.4"/>
        <emitter type="area"><rgb name="radiance" value="40, 40, 40"/></emitter>
    </shape>
</scene>
