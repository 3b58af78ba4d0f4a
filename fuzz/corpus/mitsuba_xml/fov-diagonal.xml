<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: fov 50 measured along the diagonal (fov_axis "diagonal") on a 64 x 48 film.
  Scene content from include/fov-stage.xml (squares 1 unit apart on a wall 5.5 units away); camera placed with rotate y 180 + translate.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="diagonal"/>
        <transform name="to_world">
            <rotate y="1" angle="180"/>
            <translate z="3.5"/>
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

    <include filename="include/fov-stage.xml"/>
</scene>
