<?xml version="1.0" encoding="utf-8"?>
<!--
  Shared stage for the fov-* / focal-length golden scenes (pulled in with <include>): a grey
  back wall at z = -2 with a 5 x 3 grid of coloured squares (1 unit apart) as a ruler for the
  field of view, lit by a rectangle light behind the camera. Everything faces +z.
-->
<scene version="3.0.0">
    <bsdf type="diffuse" id="fov-grey"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    <bsdf type="diffuse" id="fov-a"><rgb name="reflectance" value="0.9, 0.2, 0.1"/></bsdf>
    <bsdf type="diffuse" id="fov-b"><rgb name="reflectance" value="0.1, 0.8, 0.2"/></bsdf>
    <bsdf type="diffuse" id="fov-c"><rgb name="reflectance" value="0.1, 0.2, 0.9"/></bsdf>

    <shape type="rectangle">
        <transform name="to_world"><scale x="5" y="4"/><translate z="-2"/></transform>
        <ref id="fov-grey"/>
    </shape>

    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="-2" y="1" z="-1.99"/></transform><ref id="fov-a"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="-1" y="1" z="-1.99"/></transform><ref id="fov-b"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="0" y="1" z="-1.99"/></transform><ref id="fov-c"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="1" y="1" z="-1.99"/></transform><ref id="fov-a"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="2" y="1" z="-1.99"/></transform><ref id="fov-b"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="-2" y="0" z="-1.99"/></transform><ref id="fov-c"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="-1" y="0" z="-1.99"/></transform><ref id="fov-a"/></shape>
    <shape type="sphere"><point name="center" x="0" y="0" z="-1.5"/><float name="radius" value="0.35"/><ref id="fov-b"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="1" y="0" z="-1.99"/></transform><ref id="fov-c"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="2" y="0" z="-1.99"/></transform><ref id="fov-a"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="-2" y="-1" z="-1.99"/></transform><ref id="fov-b"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="-1" y="-1" z="-1.99"/></transform><ref id="fov-c"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="0" y="-1" z="-1.99"/></transform><ref id="fov-a"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="1" y="-1" z="-1.99"/></transform><ref id="fov-b"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><translate x="2" y="-1" z="-1.99"/></transform><ref id="fov-c"/></shape>

    <shape type="rectangle">
        <transform name="to_world"><scale x="2" y="1.5"/><rotate y="1" angle="180"/><translate y="0.5" z="5"/></transform>
        <emitter type="area"><rgb name="radiance" value="4, 4, 4"/></emitter>
    </shape>
</scene>
