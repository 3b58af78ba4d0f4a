<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: textures on the dielectrics and on area emitters. Left sphere: roughdielectric
  (GGX) with a grey bitmap alpha (textures/grey6x4.png) and a checkerboard
  specular_transmittance. Middle sphere: dielectric with a bitmap specular_reflectance
  (textures/asym.png). Right rectangle: thindielectric with a checkerboard
  specular_reflectance and a bitmap specular_transmittance. Lights: an area rectangle with a
  checkerboard radiance (RGB colours, upsampled as reflectances, no D65) and a sphere with a
  grey bitmap radiance; a diffuse floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.3, 5" target="0, 0, 0" up="0, 1, 0"/>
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
    <texture type="bitmap" id="grey">
        <string name="filename" value="textures/grey6x4.png"/>
    </texture>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.55"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.3" y="-0.35" z="0.3"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <ref id="grey" name="alpha"/>
            <texture type="checkerboard" name="specular_transmittance">
                <rgb name="color0" value="0.9, 0.9, 0.3"/>
                <float name="color1" value="1"/>
                <transform name="to_uv">
                    <scale x="6" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.35" z="0.3"/>
        <float name="radius" value="0.6"/>
        <bsdf type="dielectric">
            <ref id="asym" name="specular_reflectance"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.6" y="0.8"/>
            <rotate y="1" angle="-25"/>
            <translate x="1.4" y="-0.2" z="0.3"/>
        </transform>
        <bsdf type="thindielectric">
            <texture type="checkerboard" name="specular_reflectance">
                <float name="color0" value="1"/>
                <float name="color1" value="0.3"/>
                <transform name="to_uv">
                    <scale x="3" y="3"/>
                </transform>
            </texture>
            <ref id="asym" name="specular_transmittance"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2" y="1"/>
            <translate y="0.8" z="-1.5"/>
        </transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="0.9, 0.5, 0.2"/>
                <rgb name="color1" value="0.2, 0.6, 0.9"/>
                <transform name="to_uv">
                    <scale x="4" y="2"/>
                </transform>
            </texture>
        </emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.3" y="2.2" z="1"/>
        <float name="radius" value="0.4"/>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="textures/grey6x4.png"/>
            </texture>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.2, 0.2, 0.22"/>
    </emitter>
</scene>
