<scene version="3.0.0">
    <shape type="cube"><bsdf type="diffuse"><float name="reflectance" value="0.25"/></bsdf></shape>
    <shape type="cube"><bsdf type="diffuse"><spectrum name="reflectance" value="0.75"/></bsdf></shape>
    <shape type="cube"><bsdf type="diffuse"><rgb name="reflectance" value="0.3"/></bsdf></shape>
    <shape type="cube"><bsdf type="diffuse"><rgb name="reflectance" value="0, 1, 0.5"/></bsdf></shape>
    <shape type="cube">
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="400:0.1, 500:0.5, 600:0.8, 700:0.9"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="400:0.1,450:0.2,  700:0.3"/>
        </bsdf>
    </shape>
    <shape type="cube">
        <bsdf type="diffuse">
            <spectrum name="reflectance" filename="spectra/ramp.spd"/>
        </bsdf>
    </shape>
</scene>
