<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: a version 0.5.0 file as Mitsuba 0.5 users wrote them, upgraded as Mitsuba 3.9.1's
  parser does: camelCase names (toWorld, fovAxis, maxDepth, intIOR, specularReflectance),
  diffuseReflectance on a diffuse bsdf (→ reflectance), a bitmap's uoffset /
  voffset / uscale / vscale (→ its to_uv), an id with a leading underscore (kept), a <default>
  whose camelCase name is left alone ($sampleCount).
-->
<scene version="0.5.0">
    <default name="sampleCount" value="64"/>
    <default name="spp" value="$sampleCount"/>

    <integrator type="path">
        <integer name="maxDepth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="48"/>
        <string name="fovAxis" value="x"/>
        <transform name="toWorld">
            <lookat origin="0, 1.4, 4" target="0, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sampleCount" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="componentFormat" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="_floor">
        <texture type="bitmap" name="diffuseReflectance">
            <string name="filename" value="textures/asym.png"/>
            <float name="uoffset" value="0.25"/>
            <float name="voffset" value="0.125"/>
            <float name="uscale" value="3"/>
            <float name="vscale" value="2"/>
        </texture>
    </bsdf>

    <shape type="rectangle">
        <transform name="toWorld"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <ref id="_floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="plastic">
            <float name="intIOR" value="1.6"/>
            <rgb name="diffuseReflectance" value="0.2, 0.4, 0.7"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0.45" z="0.2"/>
        <float name="radius" value="0.45"/>
        <bsdf type="conductor">
            <string name="material" value="Cu"/>
            <rgb name="specularReflectance" value="0.9, 0.9, 0.9"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><scale x="1.5" y="0.8"/><rotate x="1" angle="90"/><translate y="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 6, 6"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.15, 0.15, 0.15"/></emitter>
</scene>
