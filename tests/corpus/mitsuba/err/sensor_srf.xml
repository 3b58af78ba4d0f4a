<scene version="3.0.0">
    <sensor type="perspective">
        <spectrum name="srf" value="400:0, 550:1, 700:0"/>
    </sensor>
</scene>
