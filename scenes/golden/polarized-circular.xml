<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden (polarized, `stokes` integrator): Mitsuba's `circular` polarizer. In front of a large
  area light: a right-handed circular polarizer over the left half and a left-handed one
  (transmittance 0.8) over the right half, a linear polarizer (θ = 30°) behind both over the
  upper half (linear then circular: half of the linearly polarized light passes, circular),
  and a right-handed one again in front of the left-handed one over a square at the lower
  right (crossed circular polarizers: nothing passes). The stack is turned by 20° about the
  view axis. The S3 channel shows the handedness; S1 and S2 stay zero behind a circular sheet.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="stokes">
        <integrator type="path"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world">
            <lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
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

    <!-- right-handed, over the lower right: crossed with the left-handed sheet behind it -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.35"/>
            <translate x="0.6" y="-0.6" z="1.5"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="circular"/>
    </shape>
    <!-- right-handed, left half -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.6" y="1.2"/>
            <translate x="-0.6" z="1"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="circular">
            <boolean name="left_handed" value="false"/>
        </bsdf>
    </shape>
    <!-- left-handed, right half -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.6" y="1.2"/>
            <translate x="0.6" z="1"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="circular">
            <boolean name="left_handed" value="true"/>
            <rgb name="transmittance" value="0.8"/>
        </bsdf>
    </shape>
    <!-- linear polarizer behind, upper half -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.6"/>
            <translate y="0.6" z="0.5"/>
            <rotate z="1" angle="20"/>
        </transform>
        <bsdf type="polarizer">
            <float name="theta" value="30"/>
        </bsdf>
    </shape>
    <!-- the light behind -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <translate z="-0.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
</scene>
