<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: one-sided vs twosided BSDFs on disks (unit disk in local xy, normal +z).
  Top row: one-sided yellow diffuse, left disk faces the camera, right disk faces away (its
  back is black against the lit wall). Bottom row: twosided with two BSDFs (front red, back
  blue), left faces the camera (red), right faces away (blue). The floor's normal points down
  (away from the light); a twosided wrapper with one BSDF makes its upper side reflect.
  The light is a rectangle next to the camera, oriented with <lookat>.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 0.3, 4" target="0, 0, 0" up="0, 1, 0"/>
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

    <bsdf type="diffuse" id="yellow"><rgb name="reflectance" value="0.85, 0.75, 0.1"/></bsdf>
    <bsdf type="twosided" id="red-blue">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.85"/></bsdf>
    </bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <translate z="-1.5"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.6"/></bsdf>
    </shape>
    <!-- floor, normal -y, seen from above -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="90"/>
            <translate y="-1.35"/>
        </transform>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.7, 0.3"/></bsdf>
        </bsdf>
    </shape>

    <shape type="disk">
        <transform name="to_world">
            <scale value="0.55"/>
            <translate x="-0.65" y="0.62"/>
        </transform>
        <ref id="yellow"/>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.55"/>
            <rotate y="1" angle="180"/>
            <translate x="0.65" y="0.62"/>
        </transform>
        <ref id="yellow"/>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.55"/>
            <translate x="-0.65" y="-0.62"/>
        </transform>
        <ref id="red-blue"/>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <scale value="0.55"/>
            <rotate y="1" angle="160"/>
            <translate x="0.65" y="-0.62"/>
        </transform>
        <ref id="red-blue"/>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.6"/>
            <lookat origin="0.5, 2.6, 3.2" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="6, 6, 6"/>
        </emitter>
    </shape>
</scene>
