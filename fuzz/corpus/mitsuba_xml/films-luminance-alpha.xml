<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: hdrfilm pixel_format "luminance_alpha" (EXR channels Y, A; no fov and no focal_length: the default 50 mm lens on a 36 x 24 mm frame). Scene content from include/film-stage.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <!-- no fov: default focal_length 50mm -->
        <transform name="to_world">
            <lookat origin="0, 1.6, 3.6" target="0, -0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="48"/>
            <string name="pixel_format" value="luminance_alpha"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <include filename="include/film-stage.xml"/>
</scene>
