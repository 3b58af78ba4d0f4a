<scene version="3.0.0">
    <!-- hair: the defaults, pigments, and sigma_a as a texture with a scale. -->
    <bsdf type="hair" id="default"/>
    <bsdf type="hair" id="pigments">
        <float name="eumelanin" value="0.2"/>
        <float name="pheomelanin" value="0.4"/>
        <float name="scale_tilt" value="-3"/>
        <string name="int_ior" value="bk7"/>
    </bsdf>
    <bsdf type="hair" id="textured">
        <texture type="checkerboard" name="sigma_a">
            <rgb name="color0" value="0.2, 0.25, 0.7"/>
            <rgb name="color1" value="0.5"/>
        </texture>
        <float name="scale" value="200"/>
        <float name="longitudinal_roughness" value="0"/>
        <float name="azimuthal_roughness" value="1"/>
    </bsdf>
    <shape type="sphere"><ref id="default"/></shape>
    <shape type="sphere"><ref id="pigments"/><point name="center" x="2" y="0" z="0"/></shape>
    <shape type="sphere"><ref id="textured"/><point name="center" x="4" y="0" z="0"/></shape>
</scene>
