<scene version="3.0.0">
    <emitter type="spot">
        <transform name="to_world"><lookat origin="1, 2, 3" target="0, 0, 0"/></transform>
        <rgb name="intensity" value="5, 4, 3"/>
    </emitter>
    <emitter type="spot">
        <float name="cutoff_angle" value="40"/>
        <float name="beam_width" value="5"/>
    </emitter>
    <emitter type="directional">
        <vector name="direction" x="0" y="-2" z="0"/>
        <float name="irradiance" value="2"/>
    </emitter>
    <emitter type="directional"/>
</scene>
