<!-- A box lit by a lamp of a few narrow lines (a low-pressure sodium doublet at 589 nm and a
     weak mercury line at 436 nm): nearly all of the colour signal lies in two 2-nm bands,
     the case wavelength adaptivity is for. -->
<scene version="3.0.0">
    <integrator type="path">
        <integer name="max_depth" value="6"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1, 3.4" target="0, 1, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="64"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="64"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="white">
        <rgb name="reflectance" value="0.7, 0.7, 0.7"/>
    </bsdf>
    <bsdf type="diffuse" id="blue">
        <rgb name="reflectance" value="0.15, 0.25, 0.7"/>
    </bsdf>
    <bsdf type="diffuse" id="orange">
        <rgb name="reflectance" value="0.8, 0.4, 0.1"/>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <translate y="1" z="-1.2"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <rotate y="1" angle="90"/>
            <translate x="-1.2" y="1"/>
        </transform>
        <ref id="blue"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <rotate y="1" angle="-90"/>
            <translate x="1.2" y="1"/>
        </transform>
        <ref id="orange"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.4" z="0"/>
        <float name="radius" value="0.4"/>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate x="1" angle="90"/>
            <translate y="1.99"/>
        </transform>
        <emitter type="area">
            <spectrum name="radiance" value="360:0, 434.9:0, 436:20, 437.1:0, 587.9:0, 589:300, 589.6:300, 590.7:0, 830:0"/>
        </emitter>
    </shape>
</scene>
