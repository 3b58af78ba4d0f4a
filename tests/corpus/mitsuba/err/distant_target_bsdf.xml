<scene version="3.0.0">
    <sensor type="distant">
        <bsdf type="diffuse" name="target"/>
        <film type="hdrfilm">
            <integer name="width" value="1"/>
            <integer name="height" value="1"/>
        </film>
    </sensor>
</scene>
