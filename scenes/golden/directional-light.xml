<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: directional emitters (delta directions from infinity, never seen by the camera):
  one given by `direction` with an RGB irradiance, one by a lookat to_world (its +z) with a
  float irradiance (grey D65). Parallel shadows of a sphere and a cube on the floor; the
  scene's bounding sphere is what Mitsuba starts its shadow rays from.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 2.5, 5" target="0, -0.5, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.8" y="-0.4" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="25"/>
            <translate x="0.9" y="-0.6" z="0.3"/>
        </transform>
        <ref id="white"/>
    </shape>

    <emitter type="directional">
        <vector name="direction" x="1" y="-2" z="-0.5"/>
        <rgb name="irradiance" value="2, 1.5, 1"/>
    </emitter>
    <emitter type="directional">
        <transform name="to_world">
            <lookat origin="0, 0, 0" target="-1, -1.2, -1"/>
        </transform>
        <float name="irradiance" value="0.8"/>
    </emitter>
</scene>
