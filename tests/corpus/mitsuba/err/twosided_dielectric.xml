<scene version="3.0.0">
    <!-- a glass pane wrapped in twosided, as an exporter might write any material -->
    <bsdf type="twosided" id="pane">
        <bsdf type="roughdielectric">
            <float name="alpha" value="0.05"/>
        </bsdf>
    </bsdf>
    <shape type="rectangle">
        <ref id="pane"/>
    </shape>
</scene>
