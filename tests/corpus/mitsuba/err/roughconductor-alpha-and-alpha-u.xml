<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="roughconductor">
            <float name="alpha" value="0.1"/>
            <float name="alpha_u" value="0.2"/>
            <float name="alpha_v" value="0.2"/>
        </bsdf>
    </shape>
</scene>
