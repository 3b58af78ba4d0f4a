<scene version="3.0.0">
    <emitter type="projector">
        <rgb name="irradiance" value="0.5, 0.4, 0.3"/>
        <float name="fov" value="30"/>
        <string name="fov_axis" value="diagonal"/>
    </emitter>
    <emitter type="projector">
        <float name="irradiance" value="2"/>
        <float name="scale" value="3"/>
        <transform name="to_world"><lookat origin="0, 1, 0" target="0, 0, 0"/></transform>
    </emitter>
</scene>
