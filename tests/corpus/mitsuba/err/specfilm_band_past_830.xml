<scene version="3.0.0">
    <sensor type="perspective">
        <film type="specfilm">
            <spectrum name="ir" value="800:1, 1000:1"/>
        </film>
    </sensor>
</scene>
