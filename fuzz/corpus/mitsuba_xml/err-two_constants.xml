<scene version="3.0.0">
    <emitter type="constant"/>
    <emitter type="constant"/>
</scene>
