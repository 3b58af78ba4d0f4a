<scene version="3.0.0">
    <shape type="sphere">
        <emitter type="area">
            <texture type="checkerboard" name="radiance"/>
        </emitter>
    </shape>
</scene>
