<scene version="3.0.0">
    <emitter type="point">
        <point name="position" value="0, 4, 0"/>
        <rgb name="intensity" value="10, 8, 6"/>
    </emitter>
    <emitter type="point">
        <transform name="to_world">
            <translate x="1" y="2" z="3"/>
        </transform>
        <float name="intensity" value="5"/>
    </emitter>
    <emitter type="point"/>
    <emitter type="constant">
        <spectrum type="blackbody" name="radiance">
            <float name="temperature" value="3000"/>
        </spectrum>
    </emitter>
    <shape type="rectangle">
        <emitter type="area">
            <spectrum name="radiance" value="400:1, 500:2, 600:3"/>
        </emitter>
    </shape>
    <shape type="rectangle">
        <emitter type="area">
            <spectrum name="radiance" value="1"/>
        </emitter>
    </shape>
    <shape type="sphere">
        <bsdf type="diffuse"/>
        <emitter type="area">
            <float name="radiance" value="2"/>
        </emitter>
    </shape>
</scene>
