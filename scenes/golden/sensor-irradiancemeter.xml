<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: `irradiancemeter` on a rectangle facing up, lit from one side by a large spherical
  area light, with a sphere casting a partial shadow and a constant environment (large lights
  keep the meter's samples from being rare bright hits, so 8 samples per batch suffice). The film is 2×2:
  Mitsuba takes the film position (as a fraction of the film) as the sample that picks the
  point on the shape, so each pixel is the irradiance over one quarter of the rectangle.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.5" y="1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
        <sensor type="irradiancemeter">
            <sampler type="independent">
                <integer name="sample_count" value="$spp"/>
            </sampler>
            <film type="hdrfilm">
                <integer name="width" value="2"/>
                <integer name="height" value="2"/>
                <rfilter type="box"/>
                <string name="component_format" value="float32"/>
            </film>
        </sensor>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.6" y="0.8" z="0.3"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.5" y="2" z="-1"/>
        <float name="radius" value="1.2"/>
        <emitter type="area"><rgb name="radiance" value="3, 2.6, 2"/></emitter>
    </shape>
    <emitter type="constant">
        <rgb name="radiance" value="0.5, 0.6, 0.7"/>
    </emitter>
</scene>
