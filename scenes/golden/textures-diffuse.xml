<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: textures on diffuse BSDFs. Floor: an asymmetric 8-bit sRGB PNG (bilinear, repeat,
  to_uv scale 2 + translate) - checks uv orientation (v = 0 is the image's top row), the
  per-texel Jakob-Hanika upsampling and bilinear blending of spectra. Back wall: a grey PNG
  (nearest, mirror, to_uv scale 3). Left sphere: checkerboard with RGB colours and to_uv.
  Right cube: linear EXR (clamp). Disk: checkerboard whose color0 is a bitmap (by <ref>).
  OBJ with vt (flip_tex_coords default): the asymmetric PNG.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 5" target="0, -0.4, 0" up="0, 1, 0"/>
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

    <texture type="bitmap" id="asym">
        <string name="filename" value="textures/asym.png"/>
    </texture>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="textures/asym.png"/>
                <transform name="to_uv">
                    <scale x="2" y="2"/>
                    <translate x="0.1" y="0.25"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="1.5" z="-2"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="textures/grey6x4.png"/>
                <string name="filter_type" value="nearest"/>
                <string name="wrap_mode" value="mirror"/>
                <transform name="to_uv">
                    <scale x="3" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.4" y="-0.35" z="0.2"/>
        <float name="radius" value="0.65"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.9, 0.8, 0.1"/>
                <rgb name="color1" value="0.1, 0.2, 0.7"/>
                <transform name="to_uv">
                    <scale x="6" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate y="1" angle="30"/>
            <translate x="1.3" y="-0.5" z="0.3"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="textures/linear4x4.exr"/>
                <string name="wrap_mode" value="clamp"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate x="1" angle="-60"/>
            <translate x="0.1" y="-0.99" z="1.3"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <texture type="checkerboard" name="reflectance">
                    <ref id="asym" name="color0"/>
                    <float name="color1" value="0.8"/>
                    <transform name="to_uv">
                        <scale x="2" y="4"/>
                    </transform>
                </texture>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="meshes/icosahedron.obj"/>
        <transform name="to_world">
            <scale value="0.45"/>
            <translate x="0.1" y="-0.2" z="-0.8"/>
        </transform>
        <bsdf type="diffuse">
            <ref id="asym" name="reflectance"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.8"/>
            <rotate x="1" angle="90"/>
            <translate y="2.5" z="0.8"/>
        </transform>
        <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>
        <emitter type="area">
            <rgb name="radiance" value="7, 6.5, 5.5"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.15, 0.15, 0.18"/>
    </emitter>
</scene>
