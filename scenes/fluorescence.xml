<?xml version="1.0" encoding="utf-8"?>
<!--
  Fluorescence showcase (spektral-only: Mitsuba has no re-radiating BSDF). Three patches
  under a "black light" (an area emitter emitting only 360-400 nm) plus a dim white fill:
  left, an ordinary white diffuse patch (it barely shows under the near-UV);
  middle, a green fluorescent dye (excitation 380 +- 12 nm, emission 520 +- 20 nm, q 0.8);
  right, an orange one (excitation 460 +- 25 nm, emission 590 +- 20 nm, q 0.9), which the
  fill light excites. The matrices are built from these parameters (no file needed).
    cargo run --release -- render scenes/fluorescence.xml
  Written to Mitsuba XML, the fluorescent BSDFs become diffuse ones with their ordinary
  reflectance (a documented approximation).
-->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/>
            <integer name="height" value="32"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><translate x="-1"/></transform>
        <bsdf type="diffuse"><float name="reflectance" value="0.8"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/></transform>
        <bsdf type="fluorescent">
            <float name="excitation" value="380"/>
            <float name="excitation_width" value="12"/>
            <float name="emission" value="520"/>
            <float name="emission_width" value="20"/>
            <float name="quantum_yield" value="0.8"/>
            <float name="reflectance" value="0.1"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><translate x="1"/></transform>
        <bsdf type="fluorescent">
            <float name="excitation" value="460"/>
            <float name="excitation_width" value="25"/>
            <float name="emission" value="590"/>
            <float name="emission_width" value="20"/>
            <float name="quantum_yield" value="0.9"/>
            <spectrum name="reflectance" value="360:0.1, 500:0.1, 560:0.6, 830:0.7"/>
        </bsdf>
    </shape>
    <!-- black light behind the camera, facing the patches -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="20"/><rotate y="1" angle="180"/><translate z="6"/></transform>
        <emitter type="area"><spectrum name="radiance" value="360:2, 400:2"/></emitter>
    </shape>
    <!-- dim white fill -->
    <emitter type="constant"><spectrum name="radiance" value="0.3"/></emitter>
</scene>
