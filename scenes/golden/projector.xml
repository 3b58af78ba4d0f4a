<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: projector emitters with a constant irradiance (delta lights, never seen by the
  camera): one with an RGB irradiance, scale 2 and fov 40 aimed at the wall by a lookat; one
  with a float irradiance (a flat spectrum times D65), a focal_length "35mm" field of view
  and a to_world with a roll, aimed at the floor. Their square footprints have hard edges;
  a sphere casts a shadow into one. Direct light only (max_depth 2), like spot-light.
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
        <point name="center" x="-0.3" y="0.3" z="-0.8"/>
        <float name="radius" value="0.3"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
    </shape>

    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="0.5, 1, 2.5" target="-0.5, 0.5, -2" up="0, 1, 0"/>
        </transform>
        <rgb name="irradiance" value="0.9, 0.6, 0.3"/>
        <float name="scale" value="2"/>
        <float name="fov" value="40"/>
    </emitter>
    <emitter type="projector">
        <transform name="to_world">
            <lookat origin="1, 2, 0.5" target="1, -1, 0.2" up="1, 0, 1"/>
        </transform>
        <float name="irradiance" value="1.5"/>
        <string name="focal_length" value="35mm"/>
    </emitter>
</scene>
