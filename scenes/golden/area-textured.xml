<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: area emitters with a bitmap radiance (Mitsuba 3.9.1 uses the upsampled texels as
  they are, no D65), seen by the camera and lighting a diffuse floor: a rectangle with
  textures/asym.png (16×8, asymmetric: a uv flip shows), a sphere with the same image in
  nearest filtering (u = φ/2π, v = θ/π) and a disk with the grey textures/grey6x4.png
  (u = r, v = φ/2π). spektral samples points uniformly by area; Mitsuba samples the
  texture in uv and maps it onto the shape, which agrees only where the shape's uv map
  covers [0, 1]² once, as on these three (on an icosahedron OBJ whose uvs cover part of
  the square, Mitsuba's emitter sampling loses about 14% of the light that its own BSDF
  sampling finds; spektral matches the latter).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 5" target="0, 0, 0" up="0, 1, 0"/>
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
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.6"/>
            <rotate x="1" angle="-15"/>
            <translate x="-0.5" y="0.4" z="-0.5"/>
        </transform>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="textures/asym.png"/>
            </texture>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.4" y="-0.3" z="0.3"/>
        <float name="radius" value="0.6"/>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="textures/asym.png"/>
                <string name="filter_type" value="nearest"/>
            </texture>
        </emitter>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate x="1" angle="-30"/>
            <translate x="-1.4" y="-0.5" z="1"/>
        </transform>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="textures/grey6x4.png"/>
            </texture>
        </emitter>
    </shape>
</scene>
