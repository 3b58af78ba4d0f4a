<?xml version="1.0" encoding="utf-8"?>
<!--
  Dispersion showcase: looking through a dense flint prism (Schott N-SF11, Sellmeier n(λ))
  at thin white slits on black. Each slit is spread into its spectrum, blue bent most.
  Replace "N-SF11" by "bk7" (Mitsuba's constant index) to see the same scene without
  dispersion; `spektral info` tells which path the renderer takes.
-->
<scene version="3.0.0">
    <default name="spp" value="256"/>
    <default name="glass" value="N-SF11"/>
    <integrator type="path"><integer name="max_depth" value="12"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world">
            <lookat origin="0, -0.9, 6" target="0, 0.25, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="320"/>
            <integer name="height" value="240"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <!-- the prism, its axis horizontal, facing the camera with an edge -->
    <shape type="obj">
        <string name="filename" value="meshes/prism.obj"/>
        <transform name="to_world">
            <rotate y="1" angle="90"/>
            <scale value="1.6"/>
        </transform>
        <bsdf type="dielectric"><string name="int_ior" value="$glass"/></bsdf>
    </shape>

    <!-- slits far behind and above: seen through the prism, bent down into view -->
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.015"/><translate y="2.2" z="-6"/></transform>
        <emitter type="area"><rgb name="radiance" value="60, 60, 60"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.015"/><translate y="2.9" z="-6"/></transform>
        <emitter type="area"><rgb name="radiance" value="60, 60, 60"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.015"/><translate y="3.6" z="-6"/></transform>
        <emitter type="area"><rgb name="radiance" value="60, 60, 60"/></emitter>
    </shape>
    <!-- a dim grey floor so the prism has something to stand over -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="20"/><rotate x="1" angle="-90"/><translate y="-1.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.2, 0.2"/></bsdf>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.02, 0.02, 0.025"/></emitter>
</scene>
