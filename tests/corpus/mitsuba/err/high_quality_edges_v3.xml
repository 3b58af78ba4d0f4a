<scene version="3.0.0">
    <sensor type="perspective">
        <film type="hdrfilm">
            <boolean name="high_quality_edges" value="true"/>
        </film>
    </sensor>
</scene>
