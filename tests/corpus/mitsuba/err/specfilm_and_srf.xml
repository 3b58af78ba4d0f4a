<scene version="3.0.0">
    <sensor type="perspective">
        <spectrum name="srf" value="360:2, 830:2"/>
        <film type="specfilm">
            <spectrum name="b" value="400:1, 500:1"/>
        </film>
    </sensor>
</scene>
