<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `envmap` with `scale` and a to_world (rotations about y and x): the same map as
  envmap.xml, turned, over a diffuse floor that shows the sun's shadow of a cube; the camera
  looks the other way so the seam and the green patch are in view.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="80"/>
        <transform name="to_world">
            <lookat origin="0, 1, -3" target="0, 0.2, 0" up="0, 1, 0"/>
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
        <transform name="to_world">
            <scale value="2"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="20"/>
            <translate y="-0.1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.3, 0.2"/></bsdf>
    </shape>

    <emitter type="envmap">
        <string name="filename" value="textures/sky-test.exr"/>
        <float name="scale" value="1.5"/>
        <transform name="to_world">
            <rotate y="1" angle="70"/>
            <rotate x="1" angle="10"/>
        </transform>
    </emitter>
</scene>
