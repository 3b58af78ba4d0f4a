<scene version="3.0.0">
    <shape type="disk">
        <emitter type="directionalarea">
            <transform name="to_world"><translate y="1"/></transform>
        </emitter>
    </shape>
</scene>
