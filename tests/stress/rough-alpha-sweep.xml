<?xml version="1.0" encoding="utf-8"?>
<!--
  Stress (issue 8): roughconductor (material none) and roughdielectric (bk7) spheres with alpha
  1e-4, 1e-3, 0.01, 0.1, 0.5, 1 (Beckmann and GGX alternating), and two nearly edge-on
  rectangles with anisotropic alpha 1e-4 / 1. Lit by a small bright area light and a dim constant environment.
-->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="12"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world"><lookat origin="0, 0.3, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="32"/></sampler>
        <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="36"/></film>
    </sensor>
    <shape type="sphere">
        <point name="center" x="-2.5" y="0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><string name="distribution" value="beckmann"/><float name="alpha" value="0.0001"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.5" y="-0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.0001"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.5" y="0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.001"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.5" y="-0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><string name="distribution" value="beckmann"/><float name="alpha" value="0.001"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><string name="distribution" value="beckmann"/><float name="alpha" value="0.01"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="-0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.01"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.5" y="-0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><string name="distribution" value="beckmann"/><float name="alpha" value="0.1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><string name="distribution" value="beckmann"/><float name="alpha" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="-0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.5" y="0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="1"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="2.5" y="-0.55" z="0"/>
        <float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><string name="distribution" value="beckmann"/><float name="alpha" value="1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.3"/><rotate x="1" angle="-88"/><translate y="-1.3"/></transform>
        <bsdf type="roughconductor"><float name="alpha_u" value="0.0001"/><float name="alpha_v" value="1"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="0.3"/><rotate x="1" angle="-88"/><translate y="1.3"/></transform>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha_u" value="1"/><float name="alpha_v" value="0.0001"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.2"/><rotate x="1" angle="90"/><translate y="2.5" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="200, 200, 200"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1, 0.1, 0.1"/></emitter>
</scene>
