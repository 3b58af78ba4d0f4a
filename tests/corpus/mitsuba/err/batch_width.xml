<scene version="3.0.0">
    <sensor type="batch">
        <sensor type="perspective"/>
        <sensor type="perspective"/>
        <sensor type="orthographic"/>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="32"/>
        </film>
    </sensor>
</scene>
