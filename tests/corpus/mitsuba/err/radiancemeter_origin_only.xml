<scene version="3.0.0">
    <sensor type="radiancemeter">
        <point name="origin" value="0, 0, 2"/>
        <film type="hdrfilm">
            <integer name="width" value="1"/>
            <integer name="height" value="1"/>
        </film>
    </sensor>
</scene>
