<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: diffuse reflectance given as <spectrum>: uniform value, regular "lambda:v" lists
  (evenly spaced, zero outside their range: 400-700 nm), irregular lists (full and partial
  range), and an area light whose radiance is a regular <spectrum> (used as is, no D65).
  Box reconstruction filter.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, -0.4, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <!-- uniform spectrum reflectance -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.6"/></bsdf>
    </shape>
    <!-- back wall: irregular, covers only 500-640 nm (zero elsewhere) -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate y="1" z="-2"/>
        </transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="500:0.2, 560:0.9, 640:0.9"/></bsdf>
    </shape>

    <!-- regular, 50 nm steps over 400-700 nm -->
    <shape type="sphere">
        <point name="center" x="-1.3" y="-0.4" z="0.2"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="400:0.05, 450:0.1, 500:0.8, 550:0.9, 600:0.3, 650:0.2, 700:0.7"/>
        </bsdf>
    </shape>
    <!-- irregular, full 360-830 nm -->
    <shape type="sphere">
        <point name="center" x="0" y="-0.4" z="0.2"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="360:0.1, 430:0.7, 480:0.2, 555:0.9, 610:0.05, 830:0.6"/>
        </bsdf>
    </shape>
    <!-- regular, 2 points, red-ish ramp -->
    <shape type="sphere">
        <point name="center" x="1.3" y="-0.4" z="0.2"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="360:0.02, 830:0.95"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="90"/>
            <translate y="2.5" z="0.5"/>
        </transform>
        <emitter type="area">
            <spectrum name="radiance" value="360:2.5, 595:3.5, 830:5"/>
        </emitter>
    </shape>
</scene>
