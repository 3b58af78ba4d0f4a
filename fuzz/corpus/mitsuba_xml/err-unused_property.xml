<scene version="3.0.0">
    <bsdf type="diffuse" id="white">
        <rgb name="reflectance" value="0.5, 0.5, 0.5"/>
        <float name="roughness" value="0.1"/>
    </bsdf>
</scene>
