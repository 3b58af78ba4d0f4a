<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the sensor's medium (volpathmis). The camera sits in unbounded blue-tinted fog
  (homogeneous, RGB sigma_t, hg g=0.3) that fills the scene; a spot light and a point
  light shine through it onto a diffuse floor and a roughconductor sphere, which have no
  media of their own (a shape naming no medium leaves the path in the fog).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="volpathmis">
        <integer name="max_depth" value="6"/>
    </integrator>

    <medium type="homogeneous" id="fog">
        <rgb name="sigma_t" value="0.25, 0.3, 0.45"/>
        <float name="scale" value="0.6"/>
        <float name="albedo" value="0.8"/>
        <phase type="hg">
            <float name="g" value="0.3"/>
        </phase>
    </medium>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 5" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <ref id="fog" name="medium"/>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="48"/>
            <rfilter type="box"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <emitter type="spot">
        <rgb name="intensity" value="40, 36, 30"/>
        <float name="cutoff_angle" value="25"/>
        <transform name="to_world">
            <lookat origin="-1.5, 3.5, 1" target="0, -0.5, 0" up="0, 1, 0"/>
        </transform>
    </emitter>
    <emitter type="point">
        <rgb name="intensity" value="4, 5, 8"/>
        <point name="position" x="1.8" y="0.6" z="1.5"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.7"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.55, 0.5"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0" z="0"/>
        <float name="radius" value="0.7"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.25"/>
        </bsdf>
    </shape>
</scene>
