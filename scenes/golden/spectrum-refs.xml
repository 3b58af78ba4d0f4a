<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: spectrum plugins defined once with an id and named by <ref> where a spectrum is
  expected, as measured-data scenes write them: a top-level regular and irregular
  reflectance, a d65 illuminant for the area light, a blackbody used by a point light
  (defined after its use), a srgb spectrum defined inside one BSDF and reused by another,
  and one reached through an <alias>.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <spectrum type="regular" id="paint">
        <float name="wavelength_min" value="400"/>
        <float name="wavelength_max" value="700"/>
        <string name="values" value="0.05, 0.1, 0.3, 0.7, 0.85, 0.8"/>
    </spectrum>
    <spectrum type="irregular" id="leaf">
        <string name="wavelengths" value="380, 480, 550, 600, 700, 780"/>
        <string name="values" value="0.05, 0.08, 0.45, 0.15, 0.4, 0.6"/>
    </spectrum>
    <spectrum type="d65" id="daylight">
        <float name="scale" value="6"/>
    </spectrum>
    <alias id="leaf" as="foliage"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="40"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.8"/>
        </transform>
        <bsdf type="diffuse">
            <spectrum type="srgb" name="reflectance" id="stone">
                <rgb name="color" value="0.45, 0.42, 0.38"/>
            </spectrum>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="-1.3, 0, 0"/>
        <float name="radius" value="0.75"/>
        <bsdf type="diffuse"><ref name="reflectance" id="paint"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.1, 0, 0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughplastic">
            <ref name="diffuse_reflectance" id="foliage"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate y="1" angle="30"/>
            <translate x="1.4" y="-0.3" z="0"/>
        </transform>
        <bsdf type="diffuse"><ref name="reflectance" id="stone"/></bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1"/>
            <rotate x="1" angle="90"/>
            <translate x="-0.5" y="2.8" z="1"/>
        </transform>
        <emitter type="area">
            <ref name="radiance" id="daylight"/>
        </emitter>
    </shape>
    <emitter type="point">
        <point name="position" value="9, 8, 8"/>
        <ref name="intensity" id="warm"/>
    </emitter>
    <spectrum type="blackbody" id="warm">
        <float name="temperature" value="2700"/>
    </spectrum>
</scene>
