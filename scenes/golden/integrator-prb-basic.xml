<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba's `prb_basic` (BSDF sampling only in Mitsuba; the same expected image as a
  path tracer) with max_depth 4, rr_depth 2 and hidden emitters. Scene content from
  include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="prb_basic">
        <integer name="max_depth" value="4"/>
        <integer name="rr_depth" value="2"/>
        <boolean name="hide_emitters" value="true"/>
    </integrator>
    <include filename="include/bright-box.xml"/>
</scene>
