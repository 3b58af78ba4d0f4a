<scene version="3.0.0">
    <sensor type="perspective">
        <float name="shutter_open" value="0.5"/>
        <float name="shutter_close" value="0.25"/>
    </sensor>
</scene>
