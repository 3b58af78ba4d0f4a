<scene version="3.0.0">
    <texture type="bitmap" id="img">
        <string name="filename" value="../../../../scenes/golden/textures/asym.png"/>
        <string name="filter_type" value="nearest"/>
        <string name="wrap_mode" value="clamp"/>
        <boolean name="accel" value="false"/>
        <transform name="to_uv">
            <scale x="2" y="3"/>
            <translate x="0.5"/>
        </transform>
    </texture>
    <shape type="sphere">
        <bsdf type="mask">
            <texture type="checkerboard" name="opacity">
                <float name="color0" value="1"/>
                <float name="color1" value="0.25"/>
            </texture>
            <bsdf type="diffuse">
                <ref id="img" name="reflectance"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <bsdf type="bumpmap">
            <texture type="bitmap">
                <string name="filename" value="../../../../scenes/golden/textures/height.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <float name="scale" value="0.5"/>
            <boolean name="flip_invalid_normals" value="false"/>
            <boolean name="use_shadowing_function" value="false"/>
            <bsdf type="dielectric">
                <texture type="checkerboard" name="specular_transmittance">
                    <rgb name="color0" value="0.9, 0.5, 0.1"/>
                </texture>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="disk">
        <bsdf type="normalmap">
            <texture type="rawconstant" name="normalmap">
                <vector name="value" value="0.5, 0.6, 1"/>
            </texture>
            <bsdf type="conductor">
                <texture type="rawconstant" name="specular_reflectance">
                    <float name="value" value="0.7"/>
                </texture>
            </bsdf>
        </bsdf>
    </shape>
</scene>
