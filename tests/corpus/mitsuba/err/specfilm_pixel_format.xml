<scene version="3.0.0">
    <sensor type="perspective">
        <film type="specfilm">
            <spectrum name="b" value="400:1, 500:1"/>
            <string name="pixel_format" value="rgb"/>
        </film>
    </sensor>
</scene>
