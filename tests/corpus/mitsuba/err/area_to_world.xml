<scene version="3.0.0">
    <shape type="rectangle">
        <emitter type="area">
            <transform name="to_world"><translate y="1"/></transform>
        </emitter>
    </shape>
</scene>
