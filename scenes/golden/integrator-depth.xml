<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba's `depth` integrator: each pixel is the distance along the camera ray to
  the first surface, 0 (and alpha 0) where the ray meets nothing. Mitsuba returns the
  distance as a uniform spectrum, so in its spectral variants the film colour-matches it
  like radiance (d times about (1.206, 0.949, 0.910) in sRGB). Emitters and BSDFs change
  nothing; an area light is a surface like the others.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="depth"/>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 1.5, 5" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="32"/>
            <string name="pixel_format" value="rgba"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="2"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.3" z="0.2"/>
        <float name="radius" value="0.7"/>
        <bsdf type="dielectric"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="30"/>
            <translate x="1" y="-0.6" z="-0.5"/>
        </transform>
        <emitter type="area"><rgb name="radiance" value="3, 3, 3"/></emitter>
    </shape>
</scene>
