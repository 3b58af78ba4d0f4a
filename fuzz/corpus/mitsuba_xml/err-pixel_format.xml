<scene version="3.0.0">
    <sensor type="perspective">
        <film type="hdrfilm">
            <string name="pixel_format" value="rgbx"/>
        </film>
    </sensor>
</scene>
