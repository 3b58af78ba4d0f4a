<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `batch` of three sensors side by side on a 96×32 film, each rendering a 32×32
  block in file order: a perspective camera with fov_axis y (its horizontal field of
  view resolved on its own 64×32 film, as Mitsuba does before the batch resizes it), an
  orthographic camera and a perspective camera from the other side. The batch's film and
  sampler supersede the nested sensors' own.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="batch">
        <sensor type="perspective" name="front">
            <float name="fov" value="40"/>
            <string name="fov_axis" value="y"/>
            <transform name="to_world">
                <lookat origin="0, 1, 5" target="0, 0, 0" up="0, 1, 0"/>
            </transform>
            <film type="hdrfilm">
                <integer name="width" value="64"/>
                <integer name="height" value="32"/>
            </film>
        </sensor>
        <sensor type="orthographic" name="top">
            <transform name="to_world">
                <scale x="2" y="2"/>
                <lookat origin="0, 5, 0.01" target="0, 0, 0" up="0, 0, -1"/>
            </transform>
        </sensor>
        <sensor type="perspective" name="side">
            <float name="fov" value="50"/>
            <transform name="to_world">
                <lookat origin="4, 1.5, -2" target="0, 0, 0" up="0, 1, 0"/>
            </transform>
        </sensor>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/>
            <integer name="height" value="32"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.4" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.4"/>
            <rotate y="1" angle="20"/>
            <translate x="0.8" y="-0.6" z="0.2"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf>
    </shape>
    <emitter type="directional">
        <vector name="direction" x="1" y="-2" z="-0.5"/>
        <rgb name="irradiance" value="2.5, 2.2, 2"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.2, 0.25, 0.3"/>
    </emitter>
</scene>
