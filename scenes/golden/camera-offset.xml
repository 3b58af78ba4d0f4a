<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: a perspective sensor written the way Blender's Mitsuba exporter writes one:
  principal_point_offset_x/y (the lens shift: 0.12 of the film width, -0.08 of its height),
  focus_distance and shutter_open/close on a pinhole (read, no effect), fov along x, the
  film's banner off. The fov stage's grid of squares shows where the image plane went.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
        <integer name="samples_per_pass" value="16"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="58"/>
        <string name="fov_axis" value="x"/>
        <float name="principal_point_offset_x" value="0.12"/>
        <float name="principal_point_offset_y" value="-0.08"/>
        <float name="focus_distance" value="6.5"/>
        <float name="shutter_open" value="0"/>
        <float name="shutter_close" value="0.5"/>
        <float name="near_clip" value="0.1"/>
        <float name="far_clip" value="100"/>
        <transform name="to_world">
            <lookat origin="0.3, 0.2, 3.2" target="0.3, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="72"/>
            <integer name="height" value="48"/>
            <boolean name="banner" value="false"/>
            <string name="component_format" value="float32"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <include filename="include/fov-stage.xml"/>
</scene>
