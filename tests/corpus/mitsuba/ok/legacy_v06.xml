<?xml version="1.0"?>
<!-- In the style of a Mitsuba 0.6 scene (rendering-resources era): lookAt, camelCase names,
     the adaptive integrator around a path tracer, a low-discrepancy sampler, an hdrfilm
     with highQualityEdges and attachLog, sRGB colours, uv offsets and scales. -->
<scene version="0.6.0">
    <default name="maxDepth" value="8"/>
    <integrator type="adaptive">
        <float name="maxError" value="0.05"/>
        <float name="pValue" value="0.05"/>
        <integrator type="path">
            <integer name="maxDepth" value="$maxDepth"/>
            <boolean name="strictNormals" value="false" />
        </integrator>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <string name="fovAxis" value="x"/>
        <transform name="toWorld">
            <lookAt origin="0, 2, 8" target="0, 1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="ldsampler">
            <integer name="sampleCount" value="64"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/>
            <integer name="height" value="96"/>
            <boolean name="banner" value="false"/>
            <boolean name="highQualityEdges" value="true"/>
            <boolean name="attachLog" value="false"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="floor">
        <texture type="checkerboard" name="diffuseReflectance">
            <srgb name="color0" value="#808080"/>
            <srgb name="color1" value="0.2, 0.3, 0.4"/>
            <float name="uscale" value="4"/>
            <float name="vscale" value="4"/>
        </texture>
    </bsdf>
    <shape type="rectangle">
        <transform name="toWorld"><scale value="5"/><rotate x="1" angle="-90"/></transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="1" z="0"/>
        <float name="radius" value="1"/>
        <bsdf type="roughplastic">
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="0.1"/>
            <float name="intIOR" value="1.5"/>
            <srgb name="diffuseReflectance" value="0.8, 0.1, 0.1"/>
        </bsdf>
    </shape>
    <emitter type="constant"/>
</scene>
