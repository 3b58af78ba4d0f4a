<scene version="3.0.0">
    <shape type="shapegroup" id="leaf">
        <shape type="disk"/>
    </shape>
    <shape type="shapegroup" id="branch">
        <shape type="merge">
            <shape type="cylinder"/>
            <shape type="instance">
                <ref id="leaf"/>
            </shape>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="branch"/>
    </shape>
</scene>
