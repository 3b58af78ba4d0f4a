<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: hdrfilm pixel_format "xyz" (EXR channels X, Y, Z: CIE XYZ, no sRGB matrix). Scene content from include/film-stage.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 3.6" target="0, -0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="pixel_format" value="xyz"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <include filename="include/film-stage.xml"/>
</scene>
