<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: orthographic sensor. to_world scales the view volume to 3.2 × 2.4 units (a
  64 × 48 film) and looks down at the scene at an angle; near_clip 2 cuts away nothing
  in front of the camera, far_clip 12 keeps the whole stage.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="meshdir" value="meshes"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="orthographic">
        <float name="near_clip" value="2"/>
        <float name="far_clip" value="12"/>
        <transform name="to_world">
            <scale x="1.6" y="1.6"/>
            <lookat origin="1, 2.5, 6" target="0, -0.5, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="clay"><rgb name="reflectance" value="0.8, 0.55, 0.35"/></bsdf>
    <bsdf type="diffuse" id="teal"><rgb name="reflectance" value="0.2, 0.6, 0.55"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="-1.2, -0.5, -1"/>
        <float name="radius" value="0.5"/>
        <ref id="clay"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, -0.5, 0"/>
        <float name="radius" value="0.5"/>
        <ref id="teal"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="1.1, -0.6, 1.3"/>
        <float name="radius" value="0.4"/>
        <ref id="clay"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.8" y="2.5" z="1.2"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="7, 7, 7"/>
        </emitter>
    </shape>
</scene>
