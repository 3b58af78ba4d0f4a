<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: flip_normals. The camera sits inside a large sphere with flip_normals whose area
  emitter therefore shines inwards (it has no bsdf, so it reflects nothing). A rectangle whose
  normal faces the camera but with flip_normals emits away from it (the camera sees its black
  back, the wall behind glows). A small diffuse sphere with flip_normals shows its one-sided
  back (black) from outside; a disk with flip_normals faces down under a twosided wrapper.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 0.8, 4" target="0, -0.2, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.75, 0.75, 0.75"/></bsdf>

    <!-- enclosing emitter, seen from inside -->
    <shape type="sphere">
        <float name="radius" value="8"/>
        <boolean name="flip_normals" value="true"/>
        <emitter type="area">
            <rgb name="radiance" value="0.25, 0.35, 0.5"/>
        </emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="1.5"/>
            <translate y="0.5" z="-2"/>
        </transform>
        <ref id="white"/>
    </shape>

    <!-- faces +z (the camera) but emits towards -z onto the wall -->
    <shape type="rectangle">
        <boolean name="flip_normals" value="true"/>
        <transform name="to_world">
            <scale x="0.6" y="0.4"/>
            <translate x="0.9" y="0.6" z="-1.3"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="8, 5, 2"/>
        </emitter>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1" y="-0.45" z="0"/>
        <float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.4, 0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.4" y="-0.6" z="0.6"/>
        <float name="radius" value="0.4"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.9, 0.4"/></bsdf>
    </shape>
    <shape type="disk">
        <boolean name="flip_normals" value="true"/>
        <transform name="to_world">
            <scale value="0.45"/>
            <rotate x="1" angle="-90"/>
            <translate x="1.4" y="-0.99" z="0.6"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.9"/></bsdf></bsdf>
    </shape>
</scene>
