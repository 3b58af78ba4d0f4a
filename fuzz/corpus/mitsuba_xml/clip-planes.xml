<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: near_clip / far_clip. Mitsuba clips along the camera's z axis (planar), not along the
  ray. near_clip 2 removes the red sphere right in front of the camera (it still casts a
  shadow); far_clip 7.5 cuts the back of the floor and removes the back wall (black).
  The camera is placed with translate + rotate (no lookat).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="55"/>
        <float name="near_clip" value="2"/>
        <float name="far_clip" value="7.5"/>
        <transform name="to_world">
            <rotate y="1" angle="180"/>
            <rotate x="1" angle="-20"/>
            <translate y="1.2" z="4"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
            <integer name="seed" value="7"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.75, 0.75, 0.75"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1" z="-2"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="1" z="-6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.8"/></bsdf>
    </shape>
    <!-- inside the near clip distance -->
    <shape type="sphere">
        <point name="center" x="0.3" y="0.755" z="2.78"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.1, 0.1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.8, 0.2"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="25"/>
            <translate x="0.8" y="-0.6" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.4"/></bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1"/>
            <rotate x="1" angle="90"/>
            <translate x="0.3" y="3" z="4.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="20, 20, 17"/>
        </emitter>
    </shape>
</scene>
