<scene version="3.0.0">
    <emitter type="constant">
        <rgb name="radiance" value="1, inf, 1"/>
    </emitter>
</scene>
