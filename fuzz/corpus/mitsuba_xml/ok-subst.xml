<scene version="3.0.0">
    <default name="spp" value="8"/>
    <default name="res" value="64"/>
    <default name="radius" value="1.5"/>
    <default name="color" value="0.1, 0.2, 0.3"/>
    <default name="shape" value="sphere"/>
    <sensor type="perspective">
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
        </film>
    </sensor>
    <shape type="$shape">
        <float name="radius" value="$radius"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="$color"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="$radius, 0, -$radius"/>
    </shape>
</scene>
