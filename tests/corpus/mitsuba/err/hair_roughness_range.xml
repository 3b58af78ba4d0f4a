<scene version="3.0.0">
    <bsdf type="hair" id="h">
        <float name="azimuthal_roughness" value="1.5"/>
    </bsdf>
</scene>
