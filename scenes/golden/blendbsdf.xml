<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: blendbsdf. Spheres: diffuse/roughconductor (weight 0.3), roughplastic/dielectric
  (weight 0.7), and a blend of a blend (diffuse/conductor 0.5) with a roughdielectric (0.25).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="10"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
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

    <!-- striped floor: three diffuse bands -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="4"/>
            <rotate x="1" angle="-90"/>
            <translate x="-2" y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="4"/>
            <rotate x="1" angle="-90"/>
            <translate x="2" y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.3, 0.8"/></bsdf>
    </shape>
    <!-- back wall -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="2"/>
            <translate y="1" z="-2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="0.8"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.8" y="3" z="1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="8, 8, 8"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.3, 0.3"/>
    </emitter>

    <shape type="sphere">
        <point name="center" x="-1.3" y="-0.45" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.3"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.45" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.7"/>
            <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.8, 0.3, 0.1"/></bsdf>
            <bsdf type="dielectric"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.3" y="-0.45" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.25"/>
            <bsdf type="blendbsdf">
                <float name="weight" value="0.5"/>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.2"/></bsdf>
                <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
            </bsdf>
            <bsdf type="roughdielectric"><float name="alpha" value="0.2"/></bsdf>
        </bsdf>
    </shape>
</scene>
