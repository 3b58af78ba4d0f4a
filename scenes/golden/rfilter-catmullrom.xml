<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the catmullrom filter (Mitchell with B 0, C 0.5, radius 2 px) on hard edges:
  a bright tilted emitter strip seen directly, the fov stage's squares and sphere.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="70"/>
        <transform name="to_world">
            <lookat origin="0.2, -0.1, 2.6" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
            <rfilter type="catmullrom"/>
        </film>
    </sensor>

    <include filename="include/fov-stage.xml"/>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.8" y="0.04"/><rotate z="1" angle="-20"/><translate x="-0.3" y="-0.5" z="-1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="24, 20, 16"/></emitter>
    </shape>
</scene>
