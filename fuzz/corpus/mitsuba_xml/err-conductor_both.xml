<scene version="3.0.0">
    <bsdf type="conductor">
        <string name="material" value="Au"/>
        <float name="eta" value="0.2"/>
    </bsdf>
</scene>
