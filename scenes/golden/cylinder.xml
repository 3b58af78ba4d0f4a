<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: analytic cylinders (open tubes, no caps). Left: standing, p0/p1/radius. Middle:
  lying along a diagonal, wide, tilted so its inside shows. Right: the default unit cylinder
  placed by to_world (non-uniform scale of the length), flip_normals with a two-sided BSDF.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="meshdir" value="meshes"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, -0.3, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="clay"><rgb name="reflectance" value="0.8, 0.55, 0.35"/></bsdf>
    <bsdf type="diffuse" id="teal"><rgb name="reflectance" value="0.2, 0.6, 0.55"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" value="-1.3, -1, 0"/>
        <point name="p1" value="-1.3, 0.3, 0"/>
        <float name="radius" value="0.45"/>
        <ref id="clay"/>
    </shape>
    <shape type="cylinder">
        <point name="p0" value="-0.5, -0.6, 0.6"/>
        <point name="p1" value="0.5, -0.3, -0.2"/>
        <float name="radius" value="0.35"/>
        <ref id="teal"/>
    </shape>
    <shape type="cylinder">
        <boolean name="flip_normals" value="true"/>
        <transform name="to_world">
            <scale x="0.4" y="0.4" z="1.2"/>
            <rotate x="1" angle="-70"/>
            <translate x="1.3" y="-0.9" z="0.2"/>
        </transform>
        <bsdf type="twosided"><ref id="clay"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.8" y="2.5" z="1.2"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="7, 7, 7"/>
        </emitter>
    </shape>
</scene>
