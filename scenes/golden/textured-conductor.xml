<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: textures on the conductors. Left sphere: conductor with a bitmap eta
  (textures/asym.png) and a checkerboard k (floats). Middle sphere: roughconductor (GGX) with
  checkerboard eta (RGB colours) and a bitmap k, a grey bitmap alpha (textures/grey6x4.png)
  and a checkerboard specular_reflectance. Right sphere: roughconductor (Beckmann) with a
  float eta, a bitmap k, anisotropic alpha_u (bitmap) / alpha_v (checkerboard). Floor:
  roughconductor with material "none" and a bitmap specular_reflectance.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, -0.2, 0" up="0, 1, 0"/>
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
        <bsdf type="roughconductor">
            <float name="alpha" value="0.3"/>
            <texture type="bitmap" name="specular_reflectance">
                <string name="filename" value="textures/asym.png"/>
                <transform name="to_uv">
                    <scale x="3" y="3"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.4" y="-0.4" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="conductor">
            <ref id="asym" name="eta"/>
            <texture type="checkerboard" name="k">
                <float name="color0" value="0.9"/>
                <float name="color1" value="0.3"/>
                <transform name="to_uv">
                    <scale x="8" y="4"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.4" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <texture type="checkerboard" name="eta">
                <rgb name="color0" value="0.2, 0.5, 0.9"/>
                <rgb name="color1" value="0.9, 0.6, 0.3"/>
                <transform name="to_uv">
                    <scale x="6" y="3"/>
                </transform>
            </texture>
            <ref id="asym" name="k"/>
            <ref id="grey" name="alpha"/>
            <texture type="checkerboard" name="specular_reflectance">
                <float name="color0" value="1"/>
                <float name="color1" value="0.5"/>
                <transform name="to_uv">
                    <scale x="3" y="5"/>
                </transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.4" y="-0.4" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughconductor">
            <float name="eta" value="0.4"/>
            <ref id="asym" name="k"/>
            <ref id="grey" name="alpha_u"/>
            <texture type="checkerboard" name="alpha_v">
                <float name="color0" value="0.05"/>
                <float name="color1" value="0.4"/>
                <transform name="to_uv">
                    <scale x="4" y="4"/>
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
        <rgb name="radiance" value="0.3, 0.3, 0.35"/>
    </emitter>
</scene>
