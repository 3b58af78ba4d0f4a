<scene version="3.0.0">
    <integrator type="ptracer"/>
    <shape type="rectangle">
        <emitter type="directionalarea">
            <rgb name="radiance" value="1, 1, 1"/>
        </emitter>
    </shape>
</scene>
