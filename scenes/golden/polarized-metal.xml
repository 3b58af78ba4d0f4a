<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden (polarized, `stokes` integrator): a gold and an aluminium sphere (Mitsuba's
  presets, complex index η + ik) beside each other on a grey diffuse floor, under a
  constant environment and a small area light. Single reflections of unpolarized light
  polarize linearly (S1, S2 around the rims); light reflected from one sphere into the
  other picks up the conductors' retardance (S3). The diffuse floor depolarizes.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="stokes">
        <integrator type="path">
            <integer name="max_depth" value="8"/>
        </integrator>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1, 4" target="0, 0, 0" up="0, 1, 0"/>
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
        <point name="center" x="-0.62" y="0" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.62" y="0" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="conductor"><string name="material" value="Al"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate x="1" angle="90"/>
            <translate x="1" y="2.5" z="1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="10, 10, 10"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.5, 0.55, 0.6"/>
    </emitter>
</scene>
