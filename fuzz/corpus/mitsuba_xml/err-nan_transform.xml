<scene version="3.0.0">
    <shape type="cube">
        <transform name="to_world">
            <translate x="1" y="nan" z="0"/>
        </transform>
    </shape>
</scene>
