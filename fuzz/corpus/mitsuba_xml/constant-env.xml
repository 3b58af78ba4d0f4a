<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: constant environment emitter (RGB radiance, D65 upsampling), seen directly as the
  background and lighting a diffuse sphere, a diamond sphere (int_ior "diamond", float
  ext_ior 1.0), a gold sphere and a floor disk. Explicit rr_depth 3; tent reconstruction filter.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="16"/>
        <integer name="rr_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, -0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
            <rfilter type="tent"/>
        </film>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.5, 0.7, 1.0"/>
    </emitter>

    <shape type="disk">
        <transform name="to_world">
            <scale value="2.2"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.8"/>
        </transform>
        <bsdf type="diffuse"><float name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="-0.3" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.3" z="0.4"/>
        <float name="radius" value="0.5"/>
        <bsdf type="dielectric">
            <string name="int_ior" value="diamond"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.1" y="-0.3" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
</scene>
