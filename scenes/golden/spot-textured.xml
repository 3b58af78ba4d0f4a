<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: spot emitters with a projected bitmap `texture` (textures/asym.png, 16×8, an
  asymmetric pattern, so a flip or transpose of uv shows). One on the wall with Mitsuba's
  bilinear default, cutoff 25 / beam 15 and a rolled lookat (up tilted); one on the floor
  with nearest filtering and clamp wrapping, an RGB intensity and Mitsuba's default angles.
  The texture's uv is ½ + ½·(x, y)/(z·tan cutoff) of the local direction. Direct light
  only (max_depth 2), like spot-light.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 2, 5" target="0, -0.4, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2"/>
        </transform>
        <ref id="white"/>
    </shape>

    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0.3, 1, 3" target="-0.2, 0.8, -2" up="0.3, 1, 0"/>
        </transform>
        <float name="intensity" value="40"/>
        <float name="cutoff_angle" value="25"/>
        <float name="beam_width" value="15"/>
        <texture type="bitmap" name="texture">
            <string name="filename" value="textures/asym.png"/>
        </texture>
    </emitter>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0.8, 2, 1" target="0.8, -1, 0.5" up="1, 0, 0"/>
        </transform>
        <rgb name="intensity" value="20, 15, 10"/>
        <texture type="bitmap" name="texture">
            <string name="filename" value="textures/asym.png"/>
            <string name="filter_type" value="nearest"/>
            <string name="wrap_mode" value="clamp"/>
        </texture>
    </emitter>
</scene>
