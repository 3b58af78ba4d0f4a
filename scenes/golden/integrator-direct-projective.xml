<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba's `direct_projective`: direct light only (one emitter and one BSDF sample,
  MIS), whatever its max_depth says (Mitsuba fixes it at 2). Scene content from
  include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="direct_projective">
        <integer name="max_depth" value="8"/>
    </integrator>
    <include filename="include/bright-box.xml"/>
</scene>
