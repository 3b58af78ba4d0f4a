<!-- A sensor response curve (the sensor's srf), which Mitsuba 3.9.1 reads on every sensor. -->
<scene version="3.0.0">
    <sensor type="perspective">
        <spectrum name="srf" value="400:0, 550:1, 700:0"/>
    </sensor>
</scene>
