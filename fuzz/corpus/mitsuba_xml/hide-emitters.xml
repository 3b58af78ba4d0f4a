<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: path integrator with hide_emitters = true. A grey constant environment (float
  radiance, grey D65) and a spherical area light both light the scene, but camera rays pass
  through them: the background is black and the light sphere shows the wall behind it (and
  black above the wall). The mirror sphere still shows both emitters.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
        <boolean name="hide_emitters" value="true"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.8, 4.5" target="0, -0.1, 0" up="0, 1, 0"/>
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

    <emitter type="constant">
        <float name="radiance" value="0.3"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>
    </shape>
    <!-- low back wall: the light sphere is half in front of it, half in front of the sky -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="0.75"/>
            <translate y="-0.25" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.8" y="-0.4" z="0.3"/>
        <float name="radius" value="0.6"/>
        <bsdf type="conductor"><string name="material" value="none"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.8" y="0.5" z="-0.6"/>
        <float name="radius" value="0.4"/>
        <emitter type="area">
            <rgb name="radiance" value="6, 5, 3"/>
        </emitter>
    </shape>
</scene>
