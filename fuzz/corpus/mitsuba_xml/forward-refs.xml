<scene version="3.0.0">
    <shape type="sphere"><ref id="late"/></shape>
    <shape type="cube"><ref name="bsdf" id="inner"/></shape>
    <ref id="disk"/>
    <bsdf type="diffuse" id="late"><rgb name="reflectance" value="0.2, 0.4, 0.6"/></bsdf>
    <shape type="sphere"><bsdf type="twosided" id="outer"><bsdf type="roughplastic" id="inner"/></bsdf></shape>
    <shape type="disk" id="disk"><ref id="outer"/></shape>
</scene>
