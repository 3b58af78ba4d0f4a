<scene version="3.0.0">
    <integrator type="path">
        <integer name="max_depth" value="2"/>
        <integer name="rr_depth" value="3"/>
        <boolean name="hide_emitters" value="true"/>
    </integrator>
    <sensor type="perspective">
        <string name="focal_length" value="35mm"/>
        <float name="near_clip" value="0.1"/>
        <float name="far_clip" value="100"/>
        <film type="hdrfilm">
            <integer name="width" value="200"/>
            <integer name="height" value="100"/>
            <string name="pixel_format" value="rgba"/>
            <string name="component_format" value="float32"/>
            <rfilter type="box"/>
        </film>
        <sampler type="independent">
            <integer name="sample_count" value="16"/>
            <integer name="seed" value="7"/>
        </sampler>
    </sensor>
</scene>
