<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the mask BSDF. A twosided rectangle masked by a grey PNG (opacity read with eval_1,
  bilinear) hangs between the area light and the floor (shadow rays stop at masked surfaces,
  as in Mitsuba's path integrator; light passes through the transparent part only by BSDF
  sampling). A sphere with a float opacity 0.3 over a red diffuse; a rectangle whose opacity is
  a checkerboard of floats (Mitsuba's checkerboard swaps its colours in eval_1); default
  opacity 0.5 over a conductor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, -0.2, 0" up="0, 1, 0"/>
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

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="1.5" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.7"/></bsdf>
    </shape>

    <!-- masked leaf between the light and the floor -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.8" y="0.8"/>
            <rotate x="1" angle="-60"/>
            <translate x="-0.6" y="0.9" z="0.3"/>
        </transform>
        <bsdf type="mask">
            <texture type="bitmap" name="opacity">
                <string name="filename" value="textures/opacity.png"/>
            </texture>
            <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.8, 0.2"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="1.3" y="-0.45" z="0.4"/>
        <float name="radius" value="0.55"/>
        <bsdf type="mask">
            <float name="opacity" value="0.3"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.1, 0.1"/></bsdf>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.6" y="0.6"/>
            <rotate y="1" angle="20"/>
            <translate x="0.3" y="-0.35" z="-0.6"/>
        </transform>
        <bsdf type="mask">
            <texture type="checkerboard" name="opacity">
                <float name="color0" value="0.9"/>
                <float name="color1" value="0.1"/>
                <transform name="to_uv">
                    <scale x="2" y="2"/>
                </transform>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.7, 0.2"/></bsdf>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.5" y="-0.6" z="1.0"/>
        <float name="radius" value="0.4"/>
        <bsdf type="mask">
            <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2.0" y="1.5"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.3" y="2.5" z="0.3"/>
        </transform>
        <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>
        <emitter type="area">
            <rgb name="radiance" value="2.2, 2.0, 1.8"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.1, 0.1, 0.12"/>
    </emitter>
</scene>
