<scene version="3.0.0">
    <!-- circular: the default (right-handed), and a left-handed sheet with a transmittance. -->
    <shape type="rectangle"><bsdf type="circular"/></shape>
    <shape type="rectangle">
        <transform name="to_world"><translate z="1"/></transform>
        <bsdf type="circular">
            <boolean name="left_handed" value="true"/>
            <spectrum name="transmittance" value="400:0.5, 700:0.9"/>
        </bsdf>
    </shape>
</scene>
