<scene version="3.0.0">
    <emitter type="spot">
        <float name="intensity" value="3"/>
        <string name="position" value="0, 1, 0"/>
    </emitter>
</scene>
