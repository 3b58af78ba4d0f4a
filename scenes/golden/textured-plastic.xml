<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: textures on the plastics, as Bitterli-derived scenes write them. Floor: roughplastic
  (GGX, alpha 0.2) with a bitmap diffuse_reflectance (textures/asym.png, to_uv scale 3).
  Back wall: plastic with a bitmap diffuse_reflectance (by <ref>) and a checkerboard
  specular_reflectance. Left sphere: roughplastic (Beckmann, nonlinear) with a checkerboard
  diffuse_reflectance. Right sphere: plastic with a checkerboard diffuse_reflectance whose
  color1 is the bitmap.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 5" target="0, -0.3, 0" up="0, 1, 0"/>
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

    <texture type="bitmap" id="asym">
        <string name="filename" value="textures/asym.png"/>
    </texture>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="roughplastic">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.2"/>
            <texture type="bitmap" name="diffuse_reflectance">
                <string name="filename" value="textures/asym.png"/>
                <transform name="to_uv">
                    <scale x="3" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="1.5" z="-2"/>
        </transform>
        <bsdf type="plastic">
            <ref id="asym" name="diffuse_reflectance"/>
            <texture type="checkerboard" name="specular_reflectance">
                <float name="color0" value="1"/>
                <float name="color1" value="0.2"/>
                <transform name="to_uv">
                    <scale x="4" y="4"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="-0.35" z="0.3"/>
        <float name="radius" value="0.65"/>
        <bsdf type="roughplastic">
            <boolean name="nonlinear" value="true"/>
            <texture type="checkerboard" name="diffuse_reflectance">
                <rgb name="color0" value="0.9, 0.7, 0.1"/>
                <rgb name="color1" value="0.1, 0.3, 0.8"/>
                <transform name="to_uv">
                    <scale x="6" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.1" y="-0.35" z="0.3"/>
        <float name="radius" value="0.65"/>
        <bsdf type="plastic">
            <float name="int_ior" value="1.6"/>
            <texture type="checkerboard" name="diffuse_reflectance">
                <rgb name="color0" value="0.8, 0.15, 0.2"/>
                <ref id="asym" name="color1"/>
                <transform name="to_uv">
                    <scale x="4" y="2"/>
                </transform>
            </texture>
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
