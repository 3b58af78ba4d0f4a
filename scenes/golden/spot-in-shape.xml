<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: emitters other than area lights nested inside shapes, as Mitsuba 3.9.1 takes them:
  a spot inside a lamp-shade sphere (no bsdf: black, since the shape carries an emitter)
  keeps its own to_world and lights the floor as a top-level spot would; a point light
  inside a small cube with its own bsdf, which stays (the light is outside the cube).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 2.2, 4.2" target="0, 0, 0" up="0, 1, 0"/>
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

    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate y="1" z="-2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.45, 0.6"/></bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-0.7" y="1.6" z="0.2"/>
        <float name="radius" value="0.15"/>
        <emitter type="spot">
            <rgb name="intensity" value="9, 8, 6"/>
            <float name="cutoff_angle" value="30"/>
            <transform name="to_world">
                <lookat origin="-0.7, 1.4, 0.2" target="-0.4, 0, 0" up="0, 0, 1"/>
            </transform>
        </emitter>
    </shape>

    <shape type="cube">
        <transform name="to_world"><scale value="0.12"/><translate x="0.9" y="0.9" z="-0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
        <emitter type="point">
            <point name="position" x="0.9" y="0.6" z="0.2"/>
            <rgb name="intensity" value="1.5, 1.5, 1.5"/>
        </emitter>
    </shape>
</scene>
