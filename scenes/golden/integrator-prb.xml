<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: Mitsuba's differentiable `prb` integrator (llvm_ad_spectral), read as the path
  tracer its primal image is, with prb's own default max_depth of 6 (path's is unbounded:
  the bright box loses its deeper bounces). Scene content from include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="prb"/>
    <include filename="include/bright-box.xml"/>
</scene>
