<scene version="3.0.0">
    <emitter type="directional">
        <vector name="direction" x="0" y="-1" z="0"/>
        <transform name="to_world"><rotate x="1" angle="30"/></transform>
    </emitter>
</scene>
