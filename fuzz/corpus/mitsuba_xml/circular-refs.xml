<scene version="3.0.0">
    <bsdf type="twosided" id="x"><ref id="y"/></bsdf>
    <bsdf type="twosided" id="y"><ref id="x"/></bsdf>
    <shape type="sphere"><ref id="x"/></shape>
</scene>
