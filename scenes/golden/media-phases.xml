<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: phase functions in homogeneous media behind null boundaries (volpath). Four
  spheres, left to right: hg g=0.6 (green-tinted albedo), rayleigh, blendphase
  (0.35 of hg g=-0.5 over isotropic), tabphase (forward-peaked table). A small area light
  behind-left and a dim constant environment; a diffuse floor catches the shadows.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="volpath">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 6" target="0, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="40"/>
            <rfilter type="box"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.3, 0.32, 0.36"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.8"/>
            <lookat origin="-2.5, 3, -1.5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="6, 5.5, 5"/>
        </emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="8"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.8"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.5"/>
        </bsdf>
    </shape>

    <medium type="homogeneous" id="hg">
        <rgb name="sigma_t" value="0.9, 0.9, 0.9"/>
        <float name="scale" value="2.5"/>
        <rgb name="albedo" value="0.7, 0.9, 0.7"/>
        <phase type="hg">
            <float name="g" value="0.6"/>
        </phase>
    </medium>
    <medium type="homogeneous" id="rayleigh">
        <float name="sigma_t" value="1.8"/>
        <float name="albedo" value="0.9"/>
        <phase type="rayleigh"/>
    </medium>
    <medium type="homogeneous" id="blend">
        <float name="sigma_t" value="2"/>
        <float name="albedo" value="0.85"/>
        <phase type="blendphase">
            <float name="weight" value="0.35"/>
            <phase type="isotropic"/>
            <phase type="hg">
                <float name="g" value="-0.5"/>
            </phase>
        </phase>
    </medium>
    <medium type="homogeneous" id="table">
        <float name="sigma_t" value="2.2"/>
        <rgb name="albedo" value="0.9, 0.8, 0.6"/>
        <phase type="tabphase">
            <string name="values" value="0.2, 0.3, 0.5, 1.0, 2.5"/>
        </phase>
    </medium>

    <shape type="sphere">
        <point name="center" x="-2.1" y="0" z="0"/>
        <float name="radius" value="0.75"/>
        <bsdf type="null"/>
        <ref id="hg" name="interior"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0" z="0"/>
        <float name="radius" value="0.75"/>
        <bsdf type="null"/>
        <ref id="rayleigh" name="interior"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.7" y="0" z="0"/>
        <float name="radius" value="0.75"/>
        <bsdf type="null"/>
        <ref id="blend" name="interior"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.1" y="0" z="0"/>
        <float name="radius" value="0.75"/>
        <bsdf type="null"/>
        <ref id="table" name="interior"/>
    </shape>
</scene>
