<scene version="3.0.0">
    <shape type="sphere">
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <float name="color2" value="0.5"/>
            </texture>
        </bsdf>
    </shape>
</scene>
