<scene version="3.0.0">
    <shape type="cube">
        <ref id="white"/>
    </shape>
    <bsdf type="diffuse" id="white"/>
</scene>
