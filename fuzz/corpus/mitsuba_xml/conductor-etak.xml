<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: smooth conductor with explicit eta/k: RGB (unbounded upsampling, values above 1),
  regular and irregular <spectrum> lists over 360-830 nm, and plain floats.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="42"/>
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

    <bsdf type="diffuse" id="floor"><rgb name="reflectance" value="0.75, 0.75, 0.7"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="2"/>
            <translate x="-1" y="1" z="-2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.3, 0.8"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1" y="2"/>
            <translate x="1" y="1" z="-2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate y="1" angle="180"/>
            <translate z="7"/>
        </transform>
        <ref id="floor"/>
    </shape>

    <!-- RGB eta/k (gold-like values) -->
    <shape type="sphere">
        <point name="center" x="-1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor">
            <rgb name="eta" value="0.2, 0.92, 1.1"/>
            <rgb name="k" value="3.9, 2.45, 2.14"/>
        </bsdf>
    </shape>
    <!-- regular spectra -->
    <shape type="sphere">
        <point name="center" x="-0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor">
            <spectrum name="eta" value="360:1.6, 455:1.2, 550:0.6, 645:0.25, 740:0.2, 835:0.25"/>
            <spectrum name="k" value="360:1.8, 455:2.2, 550:2.8, 645:3.6, 740:4.4, 835:5.2"/>
        </bsdf>
    </shape>
    <!-- irregular spectra -->
    <shape type="sphere">
        <point name="center" x="0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor">
            <spectrum name="eta" value="350:0.3, 420:0.5, 500:1.1, 610:1.4, 840:1.5"/>
            <spectrum name="k" value="350:4.0, 470:2.0, 560:1.2, 700:2.5, 840:3.5"/>
        </bsdf>
    </shape>
    <!-- floats -->
    <shape type="sphere">
        <point name="center" x="1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="conductor">
            <float name="eta" value="1.5"/>
            <float name="k" value="0.6"/>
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
