<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: transform composition. Camera: lookat with a tilted, non-orthogonal up vector.
  Shapes: a rectangle with non-uniform scale rotated about a unit non-axis vector; an
  elliptical disk (non-uniform scale) rotated about (1,1,1)/sqrt(3); a sheared cube given as a
  4x4 <matrix>; a sphere whose center/radius compose with a to_world (uniform scale, translate);
  and a rectangle rotated about the NON-normalised axis (1, 1, 0): Mitsuba's <rotate> does not
  normalise its axis, so that rectangle is also scaled and sheared.
  The light is a rectangle placed with a <matrix>.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="48"/>
        <transform name="to_world">
            <lookat origin="0.6, 1.4, 5" target="0, -0.2, 0" up="0.3, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.45, 0.5, 0.6"/></bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.8" y="0.3"/>
            <rotate x="0" y="0.6" z="0.8" angle="40"/>
            <translate x="-1.4" y="0.3" z="0"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.2, 0.2"/></bsdf></bsdf>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale x="0.7" y="0.35"/>
            <rotate x="0.57735" y="0.57735" z="0.57735" angle="50"/>
            <translate x="1.3" y="0.4" z="0"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.8, 0.3"/></bsdf></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <matrix value="0.4 0.25 0 -0.2
                           0 0.4 0 -0.6
                           0.15 0 0.35 0.2
                           0 0 0 1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.85, 0.8, 0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="0.1" z="0"/>
        <float name="radius" value="0.5"/>
        <transform name="to_world">
            <scale value="0.8"/>
            <translate x="0.7" y="-0.75" z="0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.4, 0.9"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate x="1" y="1" z="0" angle="30"/>
            <translate x="-1.1" y="-0.5" z="0.8"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.5, 0.9"/></bsdf></bsdf>
    </shape>

    <!-- light: a 1.6 x 2 rectangle at y = 2.6 facing down (-y), as a matrix -->
    <shape type="rectangle">
        <transform name="to_world">
            <matrix value="0.8 0 0 0.3
                           0 0 -0.6 2.6
                           0 1 0 1
                           0 0 0 1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="6, 6, 6"/>
        </emitter>
    </shape>
</scene>
