<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the shapes whose files hold their own geometry (sdfgrid, ellipsoids, a B-spline
  curve) in a shapegroup, placed by a plain and by a mirroring instance (scale x by -1),
  beside a cylinder and a disk. One-sided diffuse BSDFs and a directional light make the
  normals visible.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 1.2, 4.5" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="72"/>
            <integer name="height" value="40"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <emitter type="directional">
        <vector name="direction" value="-0.5, -1, -0.6"/>
        <rgb name="irradiance" value="2.5"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.7"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>
    <shape type="shapegroup" id="kit">
        <shape type="sdfgrid">
            <string name="filename" value="volumes/sdf-shapes.vol"/>
            <string name="normals" value="analytic"/>
            <transform name="to_world">
                <translate value="-0.5, -0.5, -0.5"/>
                <scale value="0.9"/>
                <translate x="0.5" y="0.0" z="0"/>
            </transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.25, 0.6, 0.55"/></bsdf>
        </shape>
        <shape type="ellipsoids">
            <string name="filename" value="ellipsoids/ring.ply"/>
            <float name="scale_factor" value="0.25"/>
            <transform name="to_world">
                <translate x="-0.4" y="0.1" z="0.3"/>
            </transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.45, 0.2"/></bsdf>
        </shape>
        <shape type="bsplinecurve">
            <string name="filename" value="curves/hook.txt"/>
            <transform name="to_world">
                <scale value="0.5"/>
                <translate x="-0.2" y="-0.3" z="0.6"/>
            </transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.2"/></bsdf>
        </shape>
        <shape type="cylinder">
            <point name="p0" value="0.9, -0.7, 0.5"/>
            <point name="p1" value="1.1, 0.2, 0.4"/>
            <float name="radius" value="0.12"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.3, 0.6"/></bsdf>
        </shape>
        <shape type="disk">
            <transform name="to_world">
                <scale value="0.25"/>
                <rotate y="1" angle="35"/>
                <translate x="0.0" y="0.4" z="0.9"/>
            </transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.3, 0.8"/></bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="kit"/>
        <transform name="to_world"><translate x="-1.2"/></transform>
    </shape>
    <shape type="instance">
        <ref id="kit"/>
        <transform name="to_world">
            <scale x="-1"/>
            <translate x="1.2"/>
        </transform>
    </shape>
</scene>
