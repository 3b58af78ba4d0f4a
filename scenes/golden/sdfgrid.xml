<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: sdfgrid. One 24^3 signed distance grid (volumes/sdf-shapes.vol, written by
  tools/make_sdf_golden.py: a tilted torus and a sphere that the grid's +x/+y boundary cuts
  open) placed twice: directly with smooth normals (Mitsuba's default) and a checkerboard
  (an sdfgrid has uv (0, 0), so it shows color0), and through a shapegroup + rotated
  instance with analytic normals. A directional light makes the shading follow the
  normals; the open sphere shows its inside, one-sided diffuse, from the camera.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.4, 4.2" target="0, 0.1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <emitter type="constant"><rgb name="radiance" value="0.4"/></emitter>
    <emitter type="directional">
        <vector name="direction" value="-0.4, -1, -0.5"/>
        <rgb name="irradiance" value="2.5"/>
    </emitter>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.7"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>

    <shape type="sdfgrid">
        <string name="filename" value="volumes/sdf-shapes.vol"/>
        <transform name="to_world">
            <translate value="-0.5, -0.5, -0.5"/>
            <scale value="1.5"/>
            <translate x="-0.8" y="0.1"/>
        </transform>
        <bsdf type="diffuse">
            <texture name="reflectance" type="checkerboard">
                <rgb name="color0" value="0.8, 0.5, 0.3"/>
                <rgb name="color1" value="0.1, 0.1, 0.1"/>
            </texture>
        </bsdf>
    </shape>

    <shape type="shapegroup" id="sdf_group">
        <shape type="sdfgrid">
            <string name="filename" value="volumes/sdf-shapes.vol"/>
            <string name="normals" value="analytic"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.25, 0.6, 0.55"/></bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="sdf_group"/>
        <transform name="to_world">
            <translate value="-0.5, -0.5, -0.5"/>
            <scale value="1.4"/>
            <rotate y="1" angle="-50"/>
            <rotate x="1" angle="20"/>
            <translate x="0.85" y="0.05" z="-0.2"/>
        </transform>
    </shape>
</scene>
