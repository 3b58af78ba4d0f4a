<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="roughconductor">
            <float name="roughness" value="0.2"/>
        </bsdf>
    </shape>
</scene>
