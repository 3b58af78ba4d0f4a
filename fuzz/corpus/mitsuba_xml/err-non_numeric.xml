<scene version="3.0.0">
    <shape type="cube">
        <transform name="to_world">
            <rotate y="1" angle="ninety"/>
        </transform>
    </shape>
</scene>
