<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the spectral film. Three sensitivity curves, written out of alphabetical order
  (the film's channels keep the written order): a blue box, a green triangle and a broad
  red ramp; each pixel is ∫ L(λ)·S(λ) dλ of what the camera sees. A lit diffuse sphere with
  an RGB reflectance, a spectral floor (a reflectance curve with a dip), an area light
  with a rising spectrum overhead and a flat-spectrum environment.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 4" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="specfilm">
            <integer name="width" value="40"/>
            <integer name="height" value="32"/>
            <string name="component_format" value="float32"/>
            <spectrum name="short" value="420:0, 425:1, 475:1, 480:0"/>
            <spectrum name="mid" value="500:0, 550:2, 600:0"/>
            <spectrum name="long" value="560:0, 620:0.5, 700:1, 720:0"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="400:0.6, 500:0.5, 550:0.1, 600:0.5, 700:0.7"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.8"/><rotate x="1" angle="90"/><translate x="0.8" y="2.2" z="0.3"/>
        </transform>
        <emitter type="area">
            <spectrum name="radiance" value="400:1, 550:3, 700:6"/>
        </emitter>
    </shape>
    <emitter type="constant"><spectrum name="radiance" value="0.3"/></emitter>
</scene>
