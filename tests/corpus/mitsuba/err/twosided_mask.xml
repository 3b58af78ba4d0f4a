<scene version="3.0.0">
    <shape type="rectangle">
        <bsdf type="twosided">
            <bsdf type="diffuse"/>
            <bsdf type="mask">
                <float name="opacity" value="0.5"/>
                <bsdf type="diffuse"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
