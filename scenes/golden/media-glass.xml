<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: media behind refracting boundaries (volpath). Left: a smooth dielectric sphere
  (int_ior 1.5) holding a purely absorbing medium with RGB sigma_t (Beer–Lambert colour);
  middle: a roughdielectric cube holding a scattering medium without emitter sampling
  (sample_emitters false, albedo 0.95); right: a thindielectric sphere holding a
  scattering medium (its transmission is a null crossing). Constant environment, a
  checkerboard floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="volpath">
        <integer name="max_depth" value="12"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 2, 6" target="0, 0, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="1"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.8"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.15"/>
                <rgb name="color1" value="0.6"/>
                <transform name="to_uv">
                    <scale x="6" y="6"/>
                </transform>
            </texture>
        </bsdf>
    </shape>

    <medium type="homogeneous" id="ink">
        <rgb name="sigma_t" value="0.1, 0.6, 0.9"/>
        <float name="scale" value="3"/>
        <float name="albedo" value="0"/>
    </medium>
    <medium type="homogeneous" id="milk">
        <float name="sigma_t" value="3"/>
        <float name="albedo" value="0.95"/>
        <boolean name="sample_emitters" value="false"/>
    </medium>
    <medium type="homogeneous" id="haze">
        <rgb name="sigma_t" value="0.8, 0.5, 0.3"/>
        <float name="scale" value="2"/>
        <rgb name="albedo" value="0.9, 0.9, 0.6"/>
    </medium>

    <shape type="sphere">
        <point name="center" x="-1.8" y="0" z="0"/>
        <float name="radius" value="0.8"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
        </bsdf>
        <ref id="ink" name="interior"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate y="1" angle="30"/>
            <translate y="-0.05"/>
        </transform>
        <bsdf type="roughdielectric">
            <float name="alpha" value="0.2"/>
            <float name="int_ior" value="1.33"/>
        </bsdf>
        <ref id="milk" name="interior"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.8" y="0" z="0"/>
        <float name="radius" value="0.8"/>
        <bsdf type="thindielectric"/>
        <ref id="haze" name="interior"/>
    </shape>
</scene>
