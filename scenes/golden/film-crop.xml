<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: a film crop window (a 48x40 window at (22, 14) of a 96x64 film: the image written
  is the window, the field of view that of the whole film), sample_border (samples also in
  the ring just outside the window, which the filter carries into its edge pixels) and a
  mitchell filter with B 0.2, C 0.4 (negative lobes). The window's edges cut through the
  squares of the fov stage; a bright strip stands just left of the window (film columns
  20-21), so the window's first columns see it only through sample_border.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="62"/>
        <transform name="to_world">
            <lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/>
            <integer name="height" value="64"/>
            <integer name="crop_offset_x" value="22"/>
            <integer name="crop_offset_y" value="14"/>
            <integer name="crop_width" value="48"/>
            <integer name="crop_height" value="40"/>
            <boolean name="sample_border" value="true"/>
            <string name="component_format" value="float32"/>
            <rfilter type="mitchell">
                <float name="B" value="0.2"/>
                <float name="C" value="0.4"/>
            </rfilter>
        </film>
    </sensor>

    <include filename="include/fov-stage.xml"/>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.3" y="0.08"/><translate x="-0.65" y="0.62" z="-1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="30, 26, 20"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.03" y="0.5"/><translate x="-1.52" y="0" z="-1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="60, 60, 60"/></emitter>
    </shape>
</scene>
