<scene version="3.0.0">
    <!-- Mitsuba 3.9.1 takes any emitter inside a shape: the spot keeps its own to_world and
         joins the scene's emitters; the lamp shape, without a bsdf, is black. -->
    <shape type="sphere" id="lamp">
        <float name="radius" value="0.1"/>
        <emitter type="spot">
            <float name="cutoff_angle" value="25"/>
            <transform name="to_world"><lookat origin="0, 2, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
        </emitter>
    </shape>
    <shape type="rectangle">
        <bsdf type="diffuse"/>
        <emitter type="point"><point name="position" x="1" y="1" z="1"/></emitter>
    </shape>
</scene>
