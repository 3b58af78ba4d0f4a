<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: shapegroup + instance. The group holds a cylinder, a sphere on top and an OBJ
  icosahedron beside it; three instances place it with translate, rotate and a uniform
  scale (spektral flattens instances into their shapes).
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
    <shape type="shapegroup" id="totem">
        <shape type="cylinder">
            <point name="p0" value="0, 0, 0"/>
            <point name="p1" value="0, 0.8, 0"/>
            <float name="radius" value="0.2"/>
            <ref id="clay"/>
        </shape>
        <shape type="sphere">
            <point name="center" value="0, 1.0, 0"/>
            <float name="radius" value="0.22"/>
            <ref id="teal"/>
        </shape>
        <shape type="obj">
            <string name="filename" value="$meshdir/icosahedron.obj"/>
            <transform name="to_world">
                <scale value="0.2"/>
                <translate x="0.4" y="0.2" z="0"/>
            </transform>
            <ref id="clay"/>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world"><translate x="-1.3" y="-1" z="0"/></transform>
    </shape>
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world">
            <rotate y="1" angle="60"/>
            <scale value="1.3"/>
            <translate x="0" y="-1" z="-0.3"/>
        </transform>
    </shape>
    <shape type="instance">
        <ref id="totem"/>
        <transform name="to_world">
            <rotate z="1" angle="-25"/>
            <scale value="0.8"/>
            <translate x="1.2" y="-0.9" z="0.5"/>
        </transform>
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
