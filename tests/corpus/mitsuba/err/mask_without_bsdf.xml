<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="mask">
            <float name="opacity" value="0.5"/>
        </bsdf>
    </shape>
</scene>
