<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba's `prb_projective` with its gradient-only parameters (sppc, sppp, sppi,
  guiding), which leave the primal image a path tracer's (default max_depth 6). Scene
  content from include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="prb_projective">
        <integer name="sppc" value="8"/>
        <integer name="sppp" value="4"/>
        <integer name="sppi" value="16"/>
        <string name="guiding" value="grid"/>
        <boolean name="guiding_proj" value="false"/>
    </integrator>
    <include filename="include/bright-box.xml"/>
</scene>
