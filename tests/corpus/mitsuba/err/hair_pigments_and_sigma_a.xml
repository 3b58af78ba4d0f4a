<scene version="3.0.0">
    <bsdf type="hair" id="h">
        <rgb name="sigma_a" value="0.2, 0.25, 0.7"/>
        <float name="eumelanin" value="0.5"/>
    </bsdf>
</scene>
