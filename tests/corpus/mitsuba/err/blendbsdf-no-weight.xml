<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="blendbsdf">
            <bsdf type="diffuse"/>
            <bsdf type="conductor"/>
        </bsdf>
    </shape>
</scene>
