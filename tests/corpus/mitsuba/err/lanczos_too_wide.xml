<scene version="3.0.0">
    <sensor type="perspective">
        <film type="hdrfilm">
            <rfilter type="lanczos">
                <integer name="lobes" value="40"/>
            </rfilter>
        </film>
    </sensor>
</scene>
