<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba .serialized meshes (written by reference/make_shape_meshes.py). Left:
  shapes.serialized mesh 1 (icosphere, version 4, double precision, normals). Middle: the
  same with face_normals = true. Right: mesh 0 (icosahedron, single precision, uvs, no
  normals). Front: shapes-v3.serialized (format version 3).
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
    <shape type="serialized">
        <string name="filename" value="$meshdir/shapes.serialized"/>
        <integer name="shape_index" value="1"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate x="-1.35" y="-0.4" z="0"/>
        </transform>
        <ref id="clay"/>
    </shape>
    <shape type="serialized">
        <string name="filename" value="$meshdir/shapes.serialized"/>
        <integer name="shape_index" value="1"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate y="1" angle="20"/>
            <translate x="0" y="-0.4" z="0"/>
        </transform>
        <ref id="clay"/>
    </shape>
    <shape type="serialized">
        <string name="filename" value="$meshdir/shapes.serialized"/>
        <transform name="to_world">
            <scale value="0.65"/>
            <rotate x="0.894427" y="0.447214" angle="25"/>
            <translate x="1.35" y="-0.35" z="0"/>
        </transform>
        <ref id="clay"/>
    </shape>
    <shape type="serialized">
        <string name="filename" value="$meshdir/shapes-v3.serialized"/>
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="-30"/>
            <translate x="0.7" y="-0.6" z="1.3"/>
        </transform>
        <ref id="clay"/>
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
