<scene version="3.0.0">
    <texture type="checkerboard" id="c"/>
    <shape type="sphere">
        <bsdf type="mask">
            <ref id="c" name="opacity"/>
            <bsdf type="bumpmap">
                <texture type="bitmap">
                    <string name="filename" value="../ok/meshes/tri.obj"/>
                    <string name="wrap_mode" value="wrap"/>
                </texture>
                <bsdf type="diffuse"/>
            </bsdf>
        </bsdf>
    </shape>
</scene>
