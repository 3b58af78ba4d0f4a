<scene version="3.0.0">
    <bsdf type="hair" id="h">
        <float name="int_ior" value="1.000277"/>
    </bsdf>
</scene>
