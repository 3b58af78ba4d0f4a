<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: roughconductor. Spheres: Au GGX alpha 0.15, Cu Beckmann alpha 0.3, material "none"
  Beckmann alpha 0.05 with sample_visible=false, eta/k floats GGX alpha 0.6 with a tinted
  specular_reflectance. Anisotropic: the floor (GGX alpha_u 0.05, alpha_v 0.35, Al) and the
  back wall (Beckmann alpha_u 0.4, alpha_v 0.04, eta/k floats); both are rectangles whose
  tangent (+x) is the same in spektral and Mitsuba.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 0.8, 5" target="0, -0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Al"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/>
            <float name="alpha_v" value="0.35"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="3" y="1.5"/>
            <translate y="0.4" z="-1.6"/>
        </transform>
        <bsdf type="roughconductor">
            <float name="alpha_u" value="0.4"/>
            <float name="alpha_v" value="0.04"/>
            <float name="eta" value="0.3"/>
            <float name="k" value="3.1"/>
        </bsdf>
    </shape>
    <!-- wall behind the camera, facing -z -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="5"/>
            <rotate y="1" angle="180"/>
            <translate z="7"/>
        </transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.5, 0.1"/></bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.15"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <float name="alpha" value="0.3"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.55" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <string name="material" value="none"/>
            <float name="alpha" value="0.05"/>
            <boolean name="sample_visible" value="false"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.65" y="-0.5" z="0.2"/>
        <float name="radius" value="0.5"/>
        <bsdf type="roughconductor">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.6"/>
            <float name="eta" value="1.2"/>
            <float name="k" value="2.5"/>
            <rgb name="specular_reflectance" value="0.6, 0.9, 0.7"/>
        </bsdf>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale x="2" y="1"/>
            <rotate x="1" angle="90"/>
            <translate y="3" z="1.5"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5, 5, 5"/>
        </emitter>
    </shape>
</scene>
