<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: projector emitters with a bitmap irradiance (textures/asym.png, 16×8: the image's
  aspect ratio 2 sets the footprint's height). One on the wall with scale 3, fov 40 along x
  and a rolled lookat; one on the floor with nearest filtering, fov_axis y (fov 20) and a
  float scale; a third with the default field of view (50 mm lens, the diagonal fov turned
  into x through the aspect ratio). Mitsuba 3.9.1 multiplies the upsampled texels by scale
  only (no D65). A sphere casts a shadow into the first. Direct light only (max_depth 2).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="2"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 2, 5" target="0, -0.4, 0" up="0, 1, 0"/>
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
        <point name="center" x="-0.3" y="0.6" z="-0.8"/>
        <float name="radius" value="0.25"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>

    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="0.5, 1, 2.5" target="-0.5, 0.8, -2" up="0.2, 1, 0"/>
        </transform>
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="textures/asym.png"/>
        </texture>
        <float name="scale" value="3"/>
        <float name="fov" value="40"/>
    </emitter>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="1.2, 2, 0.8" target="1.2, -1, 0.6" up="1, 0, 0.3"/>
        </transform>
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="textures/asym.png"/>
            <string name="filter_type" value="nearest"/>
        </texture>
        <float name="scale" value="2"/>
        <float name="fov" value="20"/>
        <string name="fov_axis" value="y"/>
    </emitter>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="-1.3, 2, 1.2" target="-1.3, -1, 1.0" up="0, 0, -1"/>
        </transform>
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="textures/asym.png"/>
        </texture>
        <float name="scale" value="1.5"/>
    </emitter>
</scene>
