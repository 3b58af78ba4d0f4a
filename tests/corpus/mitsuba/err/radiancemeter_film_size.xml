<scene version="3.0.0">
    <sensor type="radiancemeter">
        <point name="origin" value="0, 0, 2"/>
        <vector name="direction" value="0, 0, -1"/>
        <film type="hdrfilm">
            <integer name="width" value="4"/>
            <integer name="height" value="4"/>
        </film>
    </sensor>
</scene>
