<?xml version="1.0"?>
<!-- The aov integrator as a compositing export writes it: named and unnamed nested
     integrators (the unnamed one after named properties is _arg_0, as Mitsuba counts),
     AOVs separated by commas and spaces, a repeated name, scheduling properties. -->
<scene version="3.0.0">
    <integrator type="aov">
        <integer name="block_size" value="32"/>
        <string name="aovs" value="depth:depth,  nn:sh_normal pos:position,uv:uv, alb:albedo,si:shape_index, pi:prim_index, du:dp_du, dv:dp_dv, gn:geo_normal, nn:depth"/>
        <integrator type="path" name="beauty">
            <integer name="max_depth" value="6"/>
        </integrator>
        <integrator type="volpath"/>
        <boolean name="hide_emitters" value="false"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
    </sensor>
    <shape type="sphere"/>
</scene>
