<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the `pplastic` BSDF (Mitsuba's polarized plastic, rendered unpolarized): a purple
  GGX sphere (alpha 0.08, int_ior 1.5), an anisotropic Beckmann one (alpha_u 0.05,
  alpha_v 0.3) with a checkerboard diffuse_reflectance and the default IORs, in the bright
  box of include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>
    <include filename="include/bright-box.xml"/>
    <shape type="sphere">
        <point name="center" x="0.45" y="0.2" z="0.0"/>
        <float name="radius" value="0.28"/>
        <bsdf type="pplastic">
            <rgb name="diffuse_reflectance" value="0.25, 0.08, 0.4"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.08"/>
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.2" y="0.35" z="-0.45"/>
        <float name="radius" value="0.25"/>
        <bsdf type="pplastic">
            <texture type="checkerboard" name="diffuse_reflectance">
                <rgb name="color0" value="0.7, 0.6, 0.2"/>
                <rgb name="color1" value="0.1, 0.3, 0.6"/>
                <transform name="to_uv"><scale x="8" y="4"/></transform>
            </texture>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.3"/>
        </bsdf>
    </shape>
</scene>
