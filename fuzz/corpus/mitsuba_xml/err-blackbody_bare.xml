<scene version="3.0.0">
    <emitter type="constant">
        <blackbody name="radiance" temperature="3000"/>
    </emitter>
</scene>
