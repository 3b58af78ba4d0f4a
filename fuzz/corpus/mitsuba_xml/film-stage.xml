<?xml version="1.0" encoding="utf-8"?>
<!--
  Shared stage for the films-* golden scenes (pulled in with <include>): a floor disk with
  three spheres under a rectangle light, nothing behind them (background pixels see nothing:
  black, alpha 0).
-->
<scene version="3.0.0">
    <bsdf type="diffuse" id="stage-floor"><rgb name="reflectance" value="0.7, 0.7, 0.65"/></bsdf>

    <shape type="disk">
        <transform name="to_world">
            <scale value="1.4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.5"/>
        </transform>
        <ref id="stage-floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="-0.1" z="0.1"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.15, 0.1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.1" y="-0.15" z="-0.5"/>
        <float name="radius" value="0.35"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.4, 0.9"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="-0.2" z="0.5"/>
        <float name="radius" value="0.3"/>
        <bsdf type="conductor"><string name="material" value="Cu"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.8" y="0.6"/>
            <rotate x="1" angle="90"/>
            <translate x="0.4" y="2.2" z="0.6"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="9, 8.5, 7.5"/>
        </emitter>
    </shape>
</scene>
