<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: smooth conductor presets Au, Cu, Ag, Al (Mitsuba's measured eta/k) in front of a
  material="none" perfect mirror (back wall), with a tinted specular_reflectance on Al.
  A diffuse orange wall behind the camera (facing the scene) shows up in the reflections.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.8, 5" target="0, -0.3, 0" up="0, 1, 0"/>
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

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.4, 0.6"/></bsdf>
    </shape>
    <!-- perfect mirror back wall -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="1.5"/>
            <translate y="0.4" z="-1.6"/>
        </transform>
        <bsdf type="conductor">
            <string name="material" value="none"/>
        </bsdf>
    </shape>
    <!-- wall behind the camera, facing -z -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate y="1" angle="180"/>
            <translate z="7"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.5, 0.1"/></bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Ag"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor">
            <string name="material" value="Al"/>
            <rgb name="specular_reflectance" value="0.6, 0.9, 0.7"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2" y="1"/>
            <rotate x="1" angle="90"/>
            <translate y="3" z="1.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5, 5, 5"/>
        </emitter>
    </shape>
</scene>
