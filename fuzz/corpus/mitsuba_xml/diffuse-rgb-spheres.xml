<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: diffuse BSDF with RGB reflectances (Jakob-Hanika upsampling), including saturated and
  edge colours (0,0,1), (1,1,1), (0.95,0.85,0.05), a float reflectance, an RGB area light.
  Floor y = -1 (normal +y), back wall z = -2 (normal +z), light rectangle at y = 2.5 facing down.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 1, 5" target="0, -0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="pixel_format" value="rgb"/>
            <string name="component_format" value="float32"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="floor">
        <rgb name="reflectance" value="0.8, 0.8, 0.8"/>
    </bsdf>
    <bsdf type="diffuse" id="wall">
        <float name="reflectance" value="0.5"/>
    </bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2"/>
        </transform>
        <ref id="wall"/>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.8" y="-0.55" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.05, 0.05"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.55" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.05, 0.8, 0.1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="-0.55" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.8" y="-0.55" z="0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.95, 0.85, 0.05"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.3" z="-1.1"/>
        <float name="radius" value="0.7"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="1, 1, 1"/></bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.8"/>
            <rotate x="1" angle="90"/>
            <translate y="2.5" z="0.5"/>
        </transform>
        <ref id="wall"/>
        <emitter type="area">
            <rgb name="radiance" value="6, 5.5, 4.5"/>
        </emitter>
    </shape>
</scene>
