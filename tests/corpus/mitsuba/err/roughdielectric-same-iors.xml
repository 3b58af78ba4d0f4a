<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="roughdielectric">
            <float name="int_ior" value="1.3"/>
            <float name="ext_ior" value="1.3"/>
        </bsdf>
    </shape>
</scene>
