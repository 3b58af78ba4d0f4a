<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: blackbody area lights (unnormalised Planck radiance): a 3000 K disk (left) and a
  much smaller 6500 K disk (right), both above the frame facing down (disk normal +z, rotated
  to -y). Warm and cool pools of light on a white floor and wall.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.8, 5" target="0, -0.4, 0" up="0, 1, 0"/>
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
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1" y="-0.45" z="0.3"/>
        <float name="radius" value="0.55"/>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1" y="-0.45" z="0.3"/>
        <float name="radius" value="0.55"/>
        <ref id="white"/>
    </shape>

    <shape type="disk">
        <transform name="to_world">
            <scale value="0.1"/>
            <rotate x="1" angle="90"/>
            <translate x="-1.3" y="2.5" z="0.5"/>
        </transform>
        <emitter type="area">
            <spectrum type="blackbody" name="radiance">
                <float name="temperature" value="3000"/>
            </spectrum>
        </emitter>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.011"/>
            <rotate x="1" angle="90"/>
            <translate x="1.3" y="2.5" z="0.5"/>
        </transform>
        <emitter type="area">
            <spectrum type="blackbody" name="radiance">
                <float name="temperature" value="6500"/>
            </spectrum>
        </emitter>
    </shape>
</scene>
