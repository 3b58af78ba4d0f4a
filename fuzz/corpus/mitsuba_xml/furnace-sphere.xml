<?xml version="1.0" encoding="utf-8"?>
<!--
  White-furnace-style test: the camera sits at the centre of a unit sphere whose inward
  facing surface is grey diffuse (albedo a = 0.5) and emits radiance E = 1 (RGB grey).
  Unbounded path length, so every pixel converges to E / (1 - a) = 2 (times the sRGB value
  of a grey RGB emitter, about (0.99992, 0.99988, 0.99990)).
-->
<scene version="3.0.0">
    <default name="spp" value="16"/>

    <integrator type="path"/>

    <sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="0, 0, 1" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="32"/>
            <integer name="height" value="32"/>
            <string name="component_format" value="float32"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>

    <shape type="sphere">
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.5"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="1"/>
        </emitter>
    </shape>
</scene>
