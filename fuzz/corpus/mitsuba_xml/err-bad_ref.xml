<scene version="3.0.0">
    <bsdf type="diffuse" id="white"/>
    <shape type="cube">
        <ref id="whte"/>
    </shape>
</scene>
