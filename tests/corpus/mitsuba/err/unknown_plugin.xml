<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="measured_polarized"/>
    </shape>
</scene>
