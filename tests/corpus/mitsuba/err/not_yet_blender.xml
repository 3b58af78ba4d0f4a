<scene version="3.0.0">
    <shape type="blender">
        <string name="name" value="Cube"/>
    </shape>
</scene>
