<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: linearcurve. A tuft of nine wavy strands thinning to their tips
  (curves/strands.txt, written by tools/make_curves_golden.py) in rough plastic, and a
  zigzag polyline with unequal radii (curves/zigzag.txt) in a rough conductor, placed by
  a to_world that scales by 1.3 (the points move, the radii stay as written) and rotates.
  Round joints and end caps, seen close; lit by a rectangular area light and a dim
  constant environment, over a diffuse floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0.1, 0.3, 2.6" target="0, 0.1, 0" up="0, 1, 0"/>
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

    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate x="1" angle="60"/>
            <translate x="0.8" y="1.8" z="1.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.6"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.45, 0.45, 0.5"/></bsdf>
    </shape>

    <shape type="linearcurve">
        <string name="filename" value="curves/strands.txt"/>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.55, 0.3, 0.12"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>

    <shape type="linearcurve">
        <string name="filename" value="curves/zigzag.txt"/>
        <transform name="to_world">
            <rotate y="1" angle="25"/>
            <scale value="1.3"/>
            <translate y="-0.7" z="-0.3"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
</scene>
