<scene version="3.0.0">
    <emitter type="point">
        <texture type="checkerboard" name="intensity"/>
    </emitter>
</scene>
