<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: ellipsoids. Seven overlapping ellipsoids of a binary PLY table
  (ellipsoids/blobs.ply, written by reference/make_ellipsoids.py: an extra attribute
  column, unnormalised quaternions, extent 1.5) in rough plastic, where light reflected
  inside a neighbour passes through it (Mitsuba culls back faces); and five of an ASCII
  table (ellipsoids/ring.ply) at the default extent 3, shrunk by scale_factor and placed
  by a to_world that rotates, scales uniformly and moves them, in a diffuse orange. An
  area light and a dim constant environment over a diffuse floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0.4, 1.6, 2.6" target="0, 0, 0" up="0, 1, 0"/>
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

    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate x="1" angle="70"/>
            <translate x="-0.8" y="2.0" z="0.8"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.35"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.45, 0.45, 0.5"/></bsdf>
    </shape>

    <shape type="ellipsoids">
        <string name="filename" value="ellipsoids/blobs.ply"/>
        <float name="extent" value="1.5"/>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.15, 0.35, 0.6"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>

    <shape type="ellipsoids">
        <string name="filename" value="ellipsoids/ring.ply"/>
        <float name="scale_factor" value="0.3"/>
        <transform name="to_world">
            <rotate y="1" angle="20"/>
            <scale value="0.9"/>
            <translate y="0.15" z="-0.2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.1"/></bsdf>
    </shape>
</scene>
