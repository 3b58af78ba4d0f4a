<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: heterogeneous media (volpathmis). Left: a density grid (1 channel, 8x6x5,
  trilinear, placed by its own bounding box with use_grid_bbox) with an RGB albedo grid
  (3 channels, nearest, wrap repeat) and hg g=0.4, inside a null cube. Right: a bare float
  sigma_t, whose constvolume fills only the unit cube [0, 1]^3 (Mitsuba's bounds), inside
  a larger null sphere: only the part of the sphere inside that cube scatters. Area light
  above, dim constant environment, diffuse floor.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="volpathmis">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0.3, 1.5, 5.5" target="0.3, 0, 0" up="0, 1, 0"/>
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
        <rgb name="radiance" value="0.25"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <lookat origin="0, 3, 0.5" target="0, 0, 0" up="0, 0, 1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="4"/>
        </emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.9"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.45"/>
        </bsdf>
    </shape>

    <medium type="heterogeneous" id="smoke">
        <volume name="sigma_t" type="gridvolume">
            <string name="filename" value="volumes/density.vol"/>
            <boolean name="use_grid_bbox" value="true"/>
            <transform name="to_world">
                <scale value="0.8"/>
                <translate x="-1.1"/>
            </transform>
        </volume>
        <volume name="albedo" type="gridvolume">
            <string name="filename" value="volumes/albedo-rgb.vol"/>
            <string name="filter_type" value="nearest"/>
            <string name="wrap_mode" value="repeat"/>
            <transform name="to_world">
                <scale value="0.8"/>
                <translate x="-1.9" y="-0.8" z="-0.8"/>
            </transform>
        </volume>
        <float name="scale" value="1.5"/>
        <phase type="hg">
            <float name="g" value="0.4"/>
        </phase>
    </medium>
    <medium type="heterogeneous" id="cornered">
        <float name="sigma_t" value="2.5"/>
        <rgb name="albedo" value="0.9, 0.6, 0.3"/>
    </medium>

    <shape type="cube">
        <transform name="to_world">
            <scale value="0.85"/>
            <translate x="-1.1"/>
        </transform>
        <bsdf type="null"/>
        <ref id="smoke" name="interior"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.2" y="0.2" z="0.2"/>
        <float name="radius" value="0.9"/>
        <bsdf type="null"/>
        <ref id="cornered" name="interior"/>
    </shape>
</scene>
