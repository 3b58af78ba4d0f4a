<?xml version="1.0" encoding="utf-8"?>
<!-- In the style of a Blender add-on export: lens shift as principal point offsets, the
     focus distance of a pinhole camera, shutter times, the film's banner switched off, a
     crop region, scheduling settings on the integrator, sampling weights on emitters. -->
<scene version="3.0.0">
    <integrator type="path">
        <integer name="max_depth" value="12"/>
        <integer name="block_size" value="32"/>
        <float name="timeout" value="-1"/>
    </integrator>
    <sensor type="perspective" id="Camera">
        <string name="fov_axis" value="x"/>
        <float name="fov" value="39.597755"/>
        <float name="principal_point_offset_x" value="0.05"/>
        <float name="principal_point_offset_y" value="-0.0"/>
        <float name="near_clip" value="0.1"/>
        <float name="far_clip" value="100.0"/>
        <float name="focus_distance" value="10.0"/>
        <float name="shutter_open" value="0.0"/>
        <float name="shutter_close" value="0.5"/>
        <transform name="to_world">
            <matrix value="-0.6859 -0.3240 0.6516 7.3589 0.7277 -0.3054 0.6142 -6.9258 0.0 0.8954 0.4453 4.9583 0 0 0 1"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="16"/>
            <integer name="seed" value="7"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="192"/>
            <integer name="height" value="108"/>
            <integer name="crop_offset_x" value="16"/>
            <integer name="crop_offset_y" value="8"/>
            <integer name="crop_width" value="128"/>
            <integer name="crop_height" value="96"/>
            <boolean name="sample_border" value="true"/>
            <boolean name="banner" value="false"/>
            <rfilter type="mitchell"><float name="B" value="0.3"/><float name="C" value="0.35"/></rfilter>
        </film>
    </sensor>
    <bsdf type="twosided" id="Material">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    </bsdf>
    <shape type="cube" id="Cube">
        <boolean name="face_normals" value="true"/>
        <ref id="Material" name="bsdf"/>
    </shape>
    <emitter type="point" id="Light">
        <point name="position" x="4.08" y="1.0" z="5.9"/>
        <rgb name="intensity" value="79.6, 79.6, 79.6"/>
        <float name="sampling_weight" value="2"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.05, 0.05, 0.05"/>
        <float name="sampling_weight" value="0.5"/>
    </emitter>
</scene>
