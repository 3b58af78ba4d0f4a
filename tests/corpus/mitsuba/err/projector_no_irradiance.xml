<scene version="3.0.0">
    <emitter type="projector">
        <float name="fov" value="30"/>
    </emitter>
</scene>
