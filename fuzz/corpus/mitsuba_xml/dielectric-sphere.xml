<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: smooth dielectric. Left: int_ior "bk7" given by name. Middle: float int_ior 1.7 with
  ext_ior "water". Right: all defaults (bk7 in air) with an RGB specular_transmittance tint.
  Coloured stripes on the back wall make the refraction visible.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="10"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0.6, 5" target="0, -0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="grey"/>
    </shape>
    <!-- back wall stripes, z = -1.5 -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="2"/>
            <translate x="-1.5" y="1" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="2"/>
            <translate x="-0.5" y="1" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.9, 0.9"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="2"/>
            <translate x="0.5" y="1" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.7, 0.1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="2"/>
            <translate x="1.5" y="1" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.1, 0.8"/></bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.2" y="-0.45" z="0.3"/>
        <float name="radius" value="0.55"/>
        <bsdf type="dielectric">
            <string name="int_ior" value="bk7"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.45" z="0.3"/>
        <float name="radius" value="0.55"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.7"/>
            <string name="ext_ior" value="water"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="-0.45" z="0.3"/>
        <float name="radius" value="0.55"/>
        <bsdf type="dielectric">
            <rgb name="specular_transmittance" value="0.9, 0.6, 0.3"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1"/>
            <rotate x="1" angle="90"/>
            <translate y="3" z="1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="8, 8, 8"/>
        </emitter>
    </shape>
</scene>
