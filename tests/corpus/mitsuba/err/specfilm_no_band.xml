<scene version="3.0.0">
    <sensor type="perspective">
        <film type="specfilm">
            <integer name="width" value="8"/>
        </film>
    </sensor>
</scene>
