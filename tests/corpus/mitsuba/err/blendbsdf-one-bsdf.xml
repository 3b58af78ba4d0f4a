<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="blendbsdf">
            <float name="weight" value="0.5"/>
            <bsdf type="diffuse"/>
        </bsdf>
    </shape>
</scene>
