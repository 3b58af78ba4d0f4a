<scene version="3.0.0">
    <shape type="shapegroup" id="post">
        <shape type="merge">
            <shape type="cylinder"/>
            <shape type="disk"/>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="post"/>
        <transform name="to_world">
            <scale x="-1"/>
        </transform>
    </shape>
</scene>
