<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: instances whose to_world mirrors (negative determinant), as a Blender export
  writes an object scaled by -1. Mitsuba carries an instance's hits through its to_world
  (normals by the inverse transpose), so a sphere stays outward and meshes whose normals
  come from their winding (computed on load, face_normals) keep the side they had in the
  group; a sphere and a mesh mirrored by their own to_world inside the group turn inward.
  A merge inside the group is instanced with it. Every BSDF is one-sided, so a surface
  turned inward shows black.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="meshdir" value="meshes"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 6" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="80"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="clay"><rgb name="reflectance" value="0.8, 0.55, 0.35"/></bsdf>
    <bsdf type="diffuse" id="teal"><rgb name="reflectance" value="0.2, 0.6, 0.55"/></bsdf>
    <bsdf type="roughplastic" id="plum">
        <rgb name="diffuse_reflectance" value="0.5, 0.25, 0.5"/>
        <float name="alpha" value="0.2"/>
    </bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>

    <shape type="shapegroup" id="set">
        <!-- computed normals (the OBJ has none) -->
        <shape type="obj">
            <string name="filename" value="$meshdir/icosahedron.obj"/>
            <transform name="to_world">
                <scale value="0.35"/>
                <translate x="-0.5" y="0" z="0"/>
            </transform>
            <ref id="clay"/>
        </shape>
        <!-- the file's own normals -->
        <shape type="ply">
            <string name="filename" value="$meshdir/icosphere.ply"/>
            <transform name="to_world">
                <scale value="0.3"/>
                <translate x="0.3" y="0" z="0.2"/>
            </transform>
            <ref id="plum"/>
        </shape>
        <!-- face normals -->
        <shape type="obj">
            <string name="filename" value="$meshdir/icosphere.obj"/>
            <boolean name="face_normals" value="true"/>
            <transform name="to_world">
                <scale value="0.28"/>
                <translate x="0.0" y="0.75" z="-0.1"/>
            </transform>
            <ref id="teal"/>
        </shape>
        <!-- an analytic sphere -->
        <shape type="sphere">
            <point name="center" value="-0.35, 0.65, 0.5"/>
            <float name="radius" value="0.2"/>
            <ref id="teal"/>
        </shape>
        <!-- a sphere mirrored by its own to_world -->
        <shape type="sphere">
            <transform name="to_world">
                <scale x="-0.18" y="0.18" z="0.18"/>
                <translate x="0.75" y="0.55" z="0.4"/>
            </transform>
            <ref id="clay"/>
        </shape>
        <!-- a merge of a card and a cube (Mitsuba merges their meshes) -->
        <shape type="merge">
            <shape type="cube">
                <transform name="to_world">
                    <scale value="0.12"/>
                    <translate x="-0.9" y="-0.2" z="0.7"/>
                </transform>
                <ref id="clay"/>
            </shape>
            <shape type="disk">
                <float name="silhouette_sampling_weight" value="1"/>
                <transform name="to_world">
                    <scale value="0.15"/>
                    <translate x="-0.1" y="-0.2" z="0.9"/>
                </transform>
                <ref id="teal"/>
            </shape>
        </shape>
        <!-- a one-sided card facing +z -->
        <shape type="rectangle">
            <transform name="to_world">
                <scale x="0.25" y="0.2"/>
                <translate x="0.9" y="-0.1" z="0.6"/>
            </transform>
            <ref id="plum"/>
        </shape>
    </shape>

    <shape type="instance">
        <ref id="set"/>
        <transform name="to_world"><translate x="-2.1" y="-0.25" z="0"/></transform>
    </shape>
    <shape type="instance">
        <ref id="set"/>
        <transform name="to_world">
            <scale x="-1"/>
            <translate x="0.1" y="-0.25" z="0"/>
        </transform>
    </shape>
    <shape type="instance">
        <ref id="set"/>
        <transform name="to_world">
            <scale x="1.1" y="1.1" z="-1.1"/>
            <rotate y="1" angle="25"/>
            <translate x="2.1" y="-0.25" z="0.2"/>
        </transform>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2.5" y="1.2"/>
            <rotate x="1" angle="120"/>
            <translate x="0" y="3.2" z="3"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5, 5, 5"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.15, 0.15, 0.18"/>
    </emitter>
</scene>
