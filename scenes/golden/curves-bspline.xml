<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: bsplinecurve. A thick hook-shaped tube whose radius swells in the middle
  (curves/hook.txt, written by tools/make_curves_golden.py), open at both ends (Mitsuba's
  B-spline has no caps, and its backfaces are culled, so the open ends show what lies
  behind), in rough plastic; and the wavy strands of curves/strands.txt as B-splines,
  through a shapegroup and an instance that rotates and scales them by 0.8 (an instance
  scales the radii too), in a rough conductor. A rectangular area light and a dim
  constant environment over a diffuse floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="5"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0.3, 0.5, 2.5" target="0, 0, 0" up="0, 1, 0"/>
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
            <translate x="-0.6" y="1.8" z="1.2"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="9, 8.5, 8"/></emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.65"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.45, 0.45, 0.5"/></bsdf>
    </shape>

    <shape type="bsplinecurve">
        <string name="filename" value="curves/hook.txt"/>
        <transform name="to_world">
            <rotate x="1" angle="-25"/>
            <rotate y="1" angle="40"/>
            <translate z="0.2"/>
        </transform>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.15, 0.35, 0.6"/>
            <float name="alpha" value="0.1"/>
        </bsdf>
    </shape>

    <shape type="shapegroup" id="strands">
        <shape type="bsplinecurve">
            <string name="filename" value="curves/strands.txt"/>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha" value="0.25"/>
            </bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="strands"/>
        <transform name="to_world">
            <rotate y="1" angle="-30"/>
            <scale value="0.8"/>
            <translate x="0.2" y="-0.15" z="-0.5"/>
        </transform>
    </shape>
</scene>
