<scene version="3.0.0">
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <string name="fov_axis" value="larger"/>
        <film type="hdrfilm">
            <integer name="width" value="200"/>
            <integer name="height" value="100"/>
            <string name="pixel_format" value="xyz"/>
            <rfilter type="tent"/>
        </film>
    </sensor>
</scene>
