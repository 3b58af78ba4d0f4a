<scene version="3.0.0">
    <sensor type="perspective">
        <film type="specfilm">
            <spectrum name="flat" value="0.5"/>
        </film>
    </sensor>
</scene>
