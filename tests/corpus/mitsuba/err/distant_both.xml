<scene version="3.0.0">
    <sensor type="distant">
        <transform name="to_world"><rotate x="1" angle="30"/></transform>
        <vector name="direction" value="0, -1, 0"/>
        <film type="hdrfilm">
            <integer name="width" value="1"/>
            <integer name="height" value="1"/>
        </film>
    </sensor>
</scene>
