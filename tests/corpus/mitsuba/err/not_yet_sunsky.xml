<scene version="3.0.0">
    <emitter type="sunsky">
        <float name="turbidity" value="3"/>
    </emitter>
    <shape type="sphere"><bsdf type="velvet"/></shape>
</scene>
