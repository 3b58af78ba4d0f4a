<scene version="3.0.0">
    <spectrum type="d65" id="sky">
        <float name="scale" value="2"/>
    </spectrum>
    <shape type="sphere">
        <bsdf type="diffuse">
            <spectrum type="irregular" name="reflectance" id="moss">
                <string name="wavelengths" value="400, 550, 700"/>
                <string name="values" value="0.1, 0.5, 0.2"/>
            </spectrum>
        </bsdf>
    </shape>
    <shape type="cube">
        <bsdf type="diffuse">
            <ref name="reflectance" id="moss"/>
        </bsdf>
        <float name="silhouette_sampling_weight" value="0.5"/>
    </shape>
    <ref id="sky"/>
    <emitter type="constant">
        <ref name="radiance" id="sky"/>
    </emitter>
</scene>
