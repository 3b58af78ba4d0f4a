<scene version="3.0.0">
    <bsdf type="dielectric">
        <rgb name="specular_transmittance" value="0.5, -0.1, 0.5"/>
    </bsdf>
</scene>
