<scene version="3.0.0">
    <bsdf type="conductor">
        <string name="material" value="Gold"/>
    </bsdf>
</scene>
