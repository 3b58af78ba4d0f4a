<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden (polarized, `stokes` integrator): a glass plane (n = 1.5 in air) seen at about
  Brewster's angle, arctan(1.5) = 56.3° from its normal, reflecting a bright wall: the
  reflection is almost purely s-polarized, i.e. horizontal (S1 ≈ S0) and
  the light transmitted onto the grey floor below is partly p-polarized. Covers
  dielectric reflection and transmission Mueller matrices and the Stokes output channels.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="stokes">
        <integrator type="path">
            <integer name="max_depth" value="6"/>
        </integrator>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world">
            <lookat origin="0, 2.219, 3.328" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <!-- the glass plane, normal +y -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.6"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>
    <!-- a grey floor under the glass -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="3"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.4"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
    <!-- the bright wall the glass reflects -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="5" y="4"/>
            <translate y="4" z="-6"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="2, 1.6, 1.2"/>
        </emitter>
    </shape>
</scene>
