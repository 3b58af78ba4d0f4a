<scene version="3.0.0">
    <bsdf type="diffuse" id="b"/>
    <include filename="cycle_a.xml"/>
</scene>
