<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: bumpmap and normalmap adapters. Sphere: bumpmap of a grey height PNG (scale 0.02)
  over diffuse (dp/du, dp/dv of the sphere's uv). Floor: normalmap from a raw RGB PNG over
  diffuse (tangent frame along dp/du of the rectangle). Cube: bumpmap with scale 0.05 over
  a rough-free conductor (delta lobes through a perturbed frame). Small sphere: normalmap of a
  rawconstant vector (a constant tilt). Mitsuba 3.9 defaults: flip_invalid_normals and the
  shadow-terminator term on.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 5" target="0, -0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <string name="pixel_format" value="rgb"/>
            <string name="component_format" value="float32"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="textures/normals.png"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv">
                    <scale x="2" y="2"/>
                </transform>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.6"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate y="1.5" z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.3, 0.5"/></bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.1" y="-0.25" z="0.2"/>
        <float name="radius" value="0.75"/>
        <bsdf type="bumpmap">
            <texture type="bitmap">
                <string name="filename" value="textures/height.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <float name="scale" value="0.02"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
        </bsdf>
    </shape>

    <shape type="cube">
        <transform name="to_world">
            <scale value="0.5"/>
            <rotate y="1" angle="35"/>
            <translate x="1.2" y="-0.5" z="0.0"/>
        </transform>
        <bsdf type="bumpmap">
            <texture type="bitmap">
                <string name="filename" value="textures/height.png"/>
            </texture>
            <float name="scale" value="0.05"/>
            <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="0.3" y="-0.65" z="1.3"/>
        <float name="radius" value="0.35"/>
        <bsdf type="normalmap">
            <texture type="rawconstant" name="normalmap">
                <vector name="value" value="0.8, 0.5, 0.9"/>
            </texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.0" y="0.8"/>
            <rotate x="1" angle="90"/>
            <translate x="0.4" y="2.5" z="0.8"/>
        </transform>
        <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>
        <emitter type="area">
            <rgb name="radiance" value="8, 7.5, 6.5"/>
        </emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.15, 0.15, 0.18"/>
    </emitter>
</scene>
