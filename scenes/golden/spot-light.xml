<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: spot emitters (delta lights, never seen by the camera). One with Mitsuba's defaults
  (cutoff_angle 20, beam_width 15) aimed by a lookat to_world, with an RGB intensity; one with
  a float intensity (grey D65), cutoff_angle 35 and beam_width 10 (a wide linear ramp); one
  with a <spectrum> intensity and beam_width = cutoff_angle (a hard edge). The cone edges
  fall on the floor and wall, so the falloff profile is in the picture. Direct light only
  (max_depth 2): with interreflection the unlit regions get heavy-tailed noise (light
  reaching them via small bright spots) that the per-value test is not built for.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 2, 5" target="0, -0.4, 0" up="0, 1, 0"/>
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
        <point name="center" x="-0.8" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>

    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="-1.5, 2.5, 1.5" target="-0.8, -1, 0.2" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="30, 20, 10"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="1.5, 2, 1" target="1.2, -1, -0.5"/>
        </transform>
        <float name="intensity" value="15"/>
        <float name="cutoff_angle" value="35"/>
        <float name="beam_width" value="10"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0, 0.5, 3" target="0.3, 0.3, -2" up="0, 1, 0"/>
        </transform>
        <spectrum name="intensity" value="400:5, 500:15, 600:25, 700:10"/>
        <float name="cutoff_angle" value="12"/>
        <float name="beam_width" value="12"/>
    </emitter>
</scene>
