<scene version="3.0.0">
    <default name="tint" value="0.7"/>
    <bsdf type="diffuse" id="included_red">
        <rgb name="reflectance" value="$tint, 0.1, 0.1"/>
    </bsdf>
</scene>
