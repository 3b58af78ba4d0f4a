<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: principled (Mitsuba's Disney BSDF). Spheres, left to right: the defaults with an
  RGB base_color; a tinted metal (metallic 0.85, roughness 0.3, spec_tint 0.5); clearcoat 1
  (gloss 0.6) with sheen 0.8, sheen_tint 0.5, flatness 0.5, specular 0.8; rough glass
  (spec_trans 0.9, eta 1.45, roughness 0.1). The floor is anisotropic (0.8) and
  textured (checkerboard metallic and roughness) on a rectangle, whose tangent spektral and
  Mitsuba share. An area light and a dim constant environment.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.9, 5" target="0, -0.35, 0" up="0, 1, 0"/>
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

    <emitter type="constant">
        <rgb name="radiance" value="0.15, 0.18, 0.25"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="principled">
            <rgb name="base_color" value="0.8, 0.7, 0.5"/>
            <texture name="roughness" type="checkerboard">
                <transform name="to_uv"><scale x="6" y="6"/></transform>
                <float name="color0" value="0.2"/>
                <float name="color1" value="0.6"/>
            </texture>
            <texture name="metallic" type="checkerboard">
                <transform name="to_uv"><scale x="3" y="3"/></transform>
                <float name="color0" value="0.9"/>
                <float name="color1" value="0.1"/>
            </texture>
            <float name="anisotropic" value="0.8"/>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.2, 0.5, 0.8"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.95, 0.65, 0.3"/>
            <float name="metallic" value="0.85"/>
            <float name="roughness" value="0.3"/>
            <float name="spec_tint" value="0.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.7, 0.15, 0.1"/>
            <float name="clearcoat" value="1"/>
            <float name="clearcoat_gloss" value="0.6"/>
            <float name="sheen" value="0.8"/>
            <float name="sheen_tint" value="0.5"/>
            <float name="flatness" value="0.5"/>
            <float name="specular" value="0.8"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.9, 0.95, 0.8"/>
            <float name="spec_trans" value="0.9"/>
            <float name="eta" value="1.45"/>
            <float name="roughness" value="0.1"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2" y="1"/>
            <rotate x="1" angle="90"/>
            <translate y="3" z="1.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5, 5, 5"/>
        </emitter>
    </shape>
</scene>
