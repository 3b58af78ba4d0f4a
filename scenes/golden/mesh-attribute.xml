<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the mesh_attribute texture on PLY meshes (meshes/attributes.ply from
  reference/make_attribute_mesh.py: float vertex_color, face_color and face_weight). Left:
  diffuse reflectance = vertex_color (each vertex's colour upsampled, the spectra
  interpolated). Middle: face_color with scale 0.7. Right: a blendbsdf whose weight is
  face_weight (a float per triangle). Front: icosphere.ply's vertex_color, stored as uchar
  0..255 and not normalised, so Mitsuba clamps it to [0, 1] (channels become 0 or 1).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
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
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.6"/>
    </emitter>
    <emitter type="directional">
        <vector name="direction" value="0, -0.8, -0.6"/>
        <rgb name="irradiance" value="2.5"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>

    <shape type="ply">
        <string name="filename" value="meshes/attributes.ply"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate x="-1.35" y="-0.4"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="vertex_color"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="meshes/attributes.ply"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate y="-0.4"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="face_color"/>
                <float name="scale" value="0.7"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="meshes/attributes.ply"/>
        <transform name="to_world">
            <scale value="0.6"/>
            <translate x="1.35" y="-0.4"/>
        </transform>
        <bsdf type="blendbsdf">
            <texture type="mesh_attribute" name="weight">
                <string name="name" value="face_weight"/>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.5, 0.5"/></bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.8, 0.1"/></bsdf>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="meshes/icosphere.ply"/>
        <transform name="to_world">
            <scale value="0.35"/>
            <translate x="-0.6" y="-0.65" z="1.4"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="vertex_color"/>
            </texture>
        </bsdf>
    </shape>
</scene>
