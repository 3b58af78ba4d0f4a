<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `envmap` from an EXR (textures/sky-test.exr, made by tools/make_envmap.py; an
  asymmetric 64x32 map with a sun, a green patch and a red stripe across the seam). The
  camera sees the map directly (its orientation and bilinear lookup), a mirror sphere
  reflects all of it, and a diffuse sphere is lit by it (importance sampling + MIS).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="70"/>
        <transform name="to_world">
            <lookat origin="0, 0.5, 4" target="0, 0.3, 0" up="0, 1, 0"/>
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

    <shape type="sphere">
        <point name="center" x="-0.9" y="0" z="0"/>
        <float name="radius" value="0.8"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0" z="0"/>
        <float name="radius" value="0.8"/>
        <bsdf type="conductor"/>
    </shape>

    <emitter type="envmap">
        <string name="filename" value="textures/sky-test.exr"/>
    </emitter>
</scene>
