<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: principledthin (Mitsuba's thin-sheet Disney BSDF). Four sheets (rectangles) stand
  between the camera and a warm area light behind them, lit from the front by a cool
  constant environment: the defaults; rough thin glass (spec_trans 0.6, eta 1.4, roughness
  0.2, anisotropic 0.5); a leaf (diff_trans 1.5, sheen 0.6, sheen_tint 0.8); and spec_tint
  0.6, flatness 0.5, diff_trans 0.5 with a textured eta and spec_trans. A sphere of thin
  material (spec_trans 0.4, diff_trans 1) on the floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.6, 5" target="0, 0, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.2, 0.25, 0.35"/>
    </emitter>

    <!-- floor -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.45"/></bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.8"/>
            <rotate y="1" angle="15"/>
            <translate x="-1.8" y="0.1" z="-0.3"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.3, 0.6, 0.9"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.8"/>
            <rotate y="1" angle="-10"/>
            <translate x="-0.6" y="0.1" z="-0.3"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.9, 0.9, 0.7"/>
            <float name="spec_trans" value="0.6"/>
            <float name="eta" value="1.4"/>
            <float name="roughness" value="0.2"/>
            <float name="anisotropic" value="0.5"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.8"/>
            <rotate y="1" angle="10"/>
            <translate x="0.6" y="0.1" z="-0.3"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.25, 0.7, 0.15"/>
            <float name="diff_trans" value="1.5"/>
            <float name="sheen" value="0.6"/>
            <float name="sheen_tint" value="0.8"/>
            <float name="roughness" value="0.6"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="0.8"/>
            <rotate y="1" angle="-15"/>
            <translate x="1.8" y="0.1" z="-0.3"/>
        </transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.8, 0.3, 0.5"/>
            <float name="spec_tint" value="0.6"/>
            <float name="flatness" value="0.5"/>
            <float name="diff_trans" value="0.5"/>
            <float name="roughness" value="0.3"/>
            <texture name="spec_trans" type="checkerboard">
                <transform name="to_uv"><scale x="4" y="4"/></transform>
                <float name="color0" value="0.2"/>
                <float name="color1" value="0.7"/>
            </texture>
            <texture name="eta" type="checkerboard">
                <transform name="to_uv"><scale x="2" y="2"/></transform>
                <float name="color0" value="1.2"/>
                <float name="color1" value="1.7"/>
            </texture>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="0" y="-0.6" z="1.2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.9, 0.6, 0.3"/>
            <float name="spec_trans" value="0.4"/>
            <float name="diff_trans" value="1"/>
            <float name="roughness" value="0.35"/>
        </bsdf>
    </shape>

    <!-- the light behind the sheets, facing them (+z) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2.2" y="0.7"/>
            <translate y="0.1" z="-2.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="3, 2.3, 1.5"/>
        </emitter>
    </shape>
</scene>
