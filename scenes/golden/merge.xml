<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the `merge` shape (Mitsuba merges its meshes per BSDF; each keeps its BSDF and
  emitter): a merge of a gold rough cube, a small emitting rectangle, a sphere and a nested
  merge, in the bright box of include/bright-box.xml.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path"/>
    <include filename="include/bright-box.xml"/>
    <shape type="merge">
        <shape type="cube">
            <transform name="to_world">
                <scale value="0.18"/>
                <rotate x="1" y="1" angle="35"/>
                <translate x="0.45" y="0.25" z="0.2"/>
            </transform>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <float name="alpha" value="0.2"/>
            </bsdf>
        </shape>
        <shape type="rectangle">
            <transform name="to_world">
                <scale x="0.08" y="0.3"/>
                <rotate y="1" angle="90"/>
                <translate x="-0.97" y="0.3"/>
            </transform>
            <emitter type="area"><rgb name="radiance" value="2, 6, 3"/></emitter>
        </shape>
        <shape type="merge">
            <shape type="sphere">
                <point name="center" x="-0.2" y="0.35" z="-0.5"/>
                <float name="radius" value="0.2"/>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
            </shape>
        </shape>
    </shape>
</scene>
