<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the `orthogonal` sampler on the
  point-light scene. spektral draws its own well-stratified samples: the mean must match.
-->
<scene version="3.0.0">
    <default name="spp" value="49"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 5" target="0, -0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="orthogonal">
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
        <point name="center" x="-0.9" y="-0.5" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.45"/>
            <rotate y="1" angle="30"/>
            <translate x="0.9" y="-0.55" z="0"/>
        </transform>
        <ref id="white"/>
    </shape>

    <emitter type="point">
        <point name="position" x="-2" y="1.5" z="1.5"/>
        <rgb name="intensity" value="8, 4, 2"/>
    </emitter>
    <emitter type="point">
        <point name="position" x="2" y="2" z="1"/>
        <float name="intensity" value="6"/>
    </emitter>
    <emitter type="point">
        <transform name="to_world">
            <translate x="0" y="0.8" z="2"/>
        </transform>
        <spectrum name="intensity" value="400:0.5, 500:1.5, 600:0.5, 700:0.2"/>
    </emitter>
</scene>
