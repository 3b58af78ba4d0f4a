<?xml version="1.0" encoding="utf-8"?>
<!--
  Cornell box for spektral reference renders (Mitsuba 3 format).
  Box interior spans [-1,1]^3, y is up, the open side faces +z where the camera sits.
  Rectangles are [-1,1]^2 in local xy with normal +z; cubes are [-1,1]^3.
  Transform children apply in order: scale, then rotate, then translate.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="39"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/>
            <integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white">
        <rgb name="reflectance" value="0.725, 0.71, 0.68"/>
    </bsdf>
    <bsdf type="diffuse" id="red">
        <rgb name="reflectance" value="0.63, 0.065, 0.05"/>
    </bsdf>
    <bsdf type="diffuse" id="green">
        <rgb name="reflectance" value="0.14, 0.45, 0.091"/>
    </bsdf>

    <!-- floor, y = -1, normal +y -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>

    <!-- ceiling, y = +1, normal -y -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="90"/>
            <translate y="1"/>
        </transform>
        <ref id="white"/>
    </shape>

    <!-- back wall, z = -1, normal +z -->
    <shape type="rectangle">
        <transform name="to_world">
            <translate z="-1"/>
        </transform>
        <ref id="white"/>
    </shape>

    <!-- left wall (red), x = -1, normal +x -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="90"/>
            <translate x="-1"/>
        </transform>
        <ref id="red"/>
    </shape>

    <!-- right wall (green), x = +1, normal -x -->
    <shape type="rectangle">
        <transform name="to_world">
            <rotate y="1" angle="-90"/>
            <translate x="1"/>
        </transform>
        <ref id="green"/>
    </shape>

    <!-- ceiling light, just below the ceiling, emitting downwards (-y) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.24" y="0.19"/>
            <rotate x="1" angle="90"/>
            <translate y="0.99"/>
        </transform>
        <ref id="white"/>
        <emitter type="area">
            <rgb name="radiance" value="17, 12, 4"/>
        </emitter>
    </shape>

    <!-- short box, front right -->
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.3" y="0.3" z="0.3"/>
            <rotate y="1" angle="-17"/>
            <translate x="0.33" y="-0.7" z="0.3"/>
        </transform>
        <ref id="white"/>
    </shape>

    <!-- tall box, back left -->
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.3" y="0.6" z="0.3"/>
            <rotate y="1" angle="18"/>
            <translate x="-0.35" y="-0.4" z="-0.3"/>
        </transform>
        <ref id="white"/>
    </shape>
</scene>
