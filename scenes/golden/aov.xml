<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the aov integrator. The film's R, G, B are the first nested integrator's image
  (a path tracer named "pt"); then pt.R/G/B/A and _arg_0.R/G/B/A (an unnamed direct
  integrator), then the AOVs in the order listed: depth (.T), position, shading and
  geometric normals, dp_du (.X/Y/Z), uv (.U/V), albedo (.R/G/B: a checkerboard on the
  floor, a roughplastic's diffuse texture, a roughconductor's value toward the normal
  times pi) and the triangle index on an OBJ icosahedron (.I). A disk floor (its prim
  index is 0 in Mitsuba, unlike a rectangle's) and a constant environment (alpha 1).
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="aov">
        <string name="aovs" value="dd:depth, pos:position, nn:sh_normal, ng:geo_normal, du:dp_du, tc:uv, alb:albedo, tri:prim_index"/>
        <integrator type="path" name="pt">
            <integer name="max_depth" value="4"/>
        </integrator>
        <integrator type="direct"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0.5, 1.8, 4.5" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="40"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="disk">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.2, 0.25, 0.3"/>
                <rgb name="color1" value="0.7, 0.6, 0.5"/>
                <transform name="to_uv"><scale x="6" y="6"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.6" z="0"/>
        <float name="radius" value="0.6"/>
        <bsdf type="roughplastic">
            <rgb name="diffuse_reflectance" value="0.8, 0.4, 0.2"/>
            <float name="alpha" value="0.2"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2" y="0.35" z="0.9"/>
        <float name="radius" value="0.35"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <float name="alpha" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="obj">
        <string name="filename" value="meshes/icosahedron.obj"/>
        <transform name="to_world"><scale value="0.5"/><rotate y="1" angle="20"/><translate x="0.8" y="0.5" z="-0.3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.4"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="2.0" z="-0.8"/>
        <float name="radius" value="0.2"/>
        <emitter type="area"><rgb name="radiance" value="15, 13, 10"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2, 0.25, 0.3"/></emitter>
</scene>
