<scene version="3.0.0">
    <path value="inc/extra"/>
    <include filename="inc/materials.xml"/>
    <include filename="camera.xml"/>
    <shape type="cube">
        <ref id="included_red"/>
    </shape>
</scene>
