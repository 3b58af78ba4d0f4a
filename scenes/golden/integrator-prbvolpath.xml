<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba's `prbvolpath` read as volpath (default max_depth 6): the bright box with a
  sphere of scattering medium behind a null boundary. Scene content from
  include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="prbvolpath"/>
    <include filename="include/bright-box.xml"/>
    <shape type="sphere">
        <point name="center" x="0.35" y="0.1" z="0.1"/>
        <float name="radius" value="0.3"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="4"/>
            <rgb name="albedo" value="0.9, 0.7, 0.5"/>
            <phase type="hg"><float name="g" value="0.4"/></phase>
        </medium>
    </shape>
</scene>
