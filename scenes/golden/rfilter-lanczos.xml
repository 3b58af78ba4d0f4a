<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the lanczos filter with 2 lobes (radius 2 px) on hard edges: a small bright
  emitter strip seen directly (its dark ringing), the fov stage's squares and sphere,
  through an orthographic sensor (which reads focus_distance too, to no effect).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="orthographic">
        <float name="focus_distance" value="4"/>
        <transform name="to_world">
            <scale value="2.4"/>
            <lookat origin="0.1, 0.1, 3" target="0.1, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
            <rfilter type="lanczos">
                <integer name="lobes" value="2"/>
            </rfilter>
        </film>
    </sensor>

    <include filename="include/fov-stage.xml"/>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.9" y="0.05"/><rotate z="1" angle="12"/><translate x="0.2" y="0.55" z="-1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="24, 20, 16"/></emitter>
    </shape>
</scene>
