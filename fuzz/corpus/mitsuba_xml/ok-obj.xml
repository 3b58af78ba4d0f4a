<scene version="3.0.0">
    <shape type="obj">
        <string name="filename" value="meshes/tri.obj"/>
    </shape>
    <path value="meshes"/>
    <shape type="obj">
        <string name="filename" value="tri.obj"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world">
            <translate value="0, 0, -1"/>
        </transform>
        <bsdf type="diffuse"/>
    </shape>
</scene>
