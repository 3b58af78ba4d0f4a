<scene version="3.0.0">
    <bsdf type="dielectric" id="glass_default"/>
    <bsdf type="dielectric" id="water_in_air">
        <string name="int_ior" value="water"/>
        <string name="ext_ior" value="air"/>
    </bsdf>
    <bsdf type="dielectric" id="numeric">
        <float name="int_ior" value="1.7"/>
        <float name="ext_ior" value="1.0"/>
        <float name="specular_reflectance" value="0.9"/>
        <rgb name="specular_transmittance" value="0.9, 0.8, 0.7"/>
    </bsdf>
    <bsdf type="dielectric" id="diamond_in_carbon_dioxide">
        <string name="int_ior" value="diamond"/>
        <string name="ext_ior" value="carbon dioxide"/>
    </bsdf>
    <bsdf type="conductor" id="mirror"/>
    <bsdf type="conductor" id="gold">
        <string name="material" value="Au"/>
        <rgb name="specular_reflectance" value="0.9"/>
    </bsdf>
    <bsdf type="conductor" id="explicit">
        <spectrum name="eta" value="400:0.2, 500:0.4, 700:0.15"/>
        <rgb name="k" value="3.5, 2.5, 1.5"/>
    </bsdf>
    <bsdf type="conductor" id="eta_only">
        <string name="material" value="none"/>
        <float name="eta" value="1.5"/>
    </bsdf>
    <bsdf type="twosided" id="two_one">
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.4, 0.6"/>
        </bsdf>
    </bsdf>
    <bsdf type="twosided" id="two_two">
        <ref id="gold"/>
        <bsdf type="diffuse"/>
    </bsdf>

    <shape type="sphere"><ref id="glass_default"/></shape>
    <shape type="sphere"><ref id="water_in_air"/></shape>
    <shape type="sphere"><ref id="numeric"/></shape>
    <shape type="sphere"><ref id="diamond_in_carbon_dioxide"/></shape>
    <shape type="sphere"><ref id="mirror"/></shape>
    <shape type="sphere"><ref id="gold"/></shape>
    <shape type="sphere"><ref id="explicit"/></shape>
    <shape type="sphere"><ref id="eta_only"/></shape>
    <shape type="sphere"><ref id="two_one"/></shape>
    <shape type="sphere"><ref name="bsdf" id="two_two"/></shape>
    <shape type="sphere">
        <bsdf type="twosided">
            <bsdf type="conductor">
                <string name="material" value="Cu_palik"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
