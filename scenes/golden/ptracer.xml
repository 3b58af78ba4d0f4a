<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the `ptracer` integrator (Mitsuba's particle tracer; spektral renders the same
  expected image by path tracing), max_depth 5, in the small Cornell-style box of
  max-depth-2.xml, with a point light beside the area light. Box filter (the particle tracer
  splats through the film's filter).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="39"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.75, 0.75, 0.72"/></bsdf>
    <bsdf type="diffuse" id="purple"><rgb name="reflectance" value="0.5, 0.1, 0.6"/></bsdf>
    <bsdf type="diffuse" id="teal"><rgb name="reflectance" value="0.1, 0.55, 0.5"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate x="1" angle="90"/><translate y="1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><translate z="-1"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate y="1" angle="90"/><translate x="-1"/></transform>
        <ref id="purple"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate y="1" angle="-90"/><translate x="1"/></transform>
        <ref id="teal"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate y="1" angle="-20"/>
            <translate x="0.35" y="-0.7" z="0.3"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.3" y="0.6" z="0.3"/>
            <rotate y="1" angle="15"/>
            <translate x="-0.35" y="-0.4" z="-0.3"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.3" y="0.25"/>
            <rotate x="1" angle="90"/>
            <translate y="0.99"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="15, 12, 8"/>
        </emitter>
    </shape>
    <emitter type="point">
        <point name="position" x="-0.5" y="0.5" z="0.5"/>
        <rgb name="intensity" value="0.5, 0.6, 0.8"/>
    </emitter>
</scene>
