<scene version="3.0.0">
    <bsdf type="dielectric">
        <string name="int_ior" value="crown glass"/>
    </bsdf>
</scene>
