<scene version="3.0.0">
    <sensor type="perspective">
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <integer name="crop_offset_x" value="40"/>
            <integer name="crop_width" value="32"/>
        </film>
    </sensor>
</scene>
