<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the `direct` integrator with 1 emitter sample and 3 BSDF samples (MIS over the two
  fractions), hide_emitters false: an area light, a point light and a constant sky light a
  diffuse floor, a diffuse sphere and a mirror (conductor "none") sphere whose reflection of
  the area light comes only from BSDF samples. (One emitter sample: Mitsuba 3.9.1 adds a delta
  light's emitter samples without dividing by their number, so with 2 the point light counts
  twice there; see reference/FACTS.md.)
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="1"/>
        <integer name="bsdf_samples" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4" target="0, 0.2, 0" up="0, 1, 0"/>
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
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="none"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.6" y="0.4"/>
            <rotate x="1" angle="60"/>
            <translate x="0.3" y="2" z="-1"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <emitter type="point">
        <point name="position" x="-2" y="2" z="2"/>
        <rgb name="intensity" value="3, 3, 4"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.1, 0.12, 0.15"/>
    </emitter>
</scene>
