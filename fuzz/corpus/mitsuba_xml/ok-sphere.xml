<scene version="3.0.0">
    <shape type="sphere" id="centered">
        <point name="center" x="1" y="2" z="3"/>
        <float name="radius" value="0.5"/>
    </shape>
    <shape type="sphere" id="nonuniform">
        <point name="center" value="0, 1, 0"/>
        <integer name="radius" value="2"/>
        <transform name="to_world">
            <scale x="2" y="1" z="1"/>
            <translate x="10"/>
        </transform>
        <boolean name="flip_normals" value="true"/>
    </shape>
</scene>
