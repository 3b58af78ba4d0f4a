<scene version="3.0.0">
    <shape type="rectangle" id="translate_value">
        <transform name="to_world">
            <translate value="1, 2, 3"/>
        </transform>
    </shape>
    <shape type="rectangle" id="translate_then_rotate">
        <transform name="to_world">
            <translate x="1"/>
            <rotate z="1" angle="90"/>
        </transform>
    </shape>
    <shape type="rectangle" id="rotate_axis_value">
        <transform name="to_world">
            <rotate value="1, 1, 0" angle="30"/>
        </transform>
    </shape>
    <shape type="rectangle" id="rotate_unnormalised_axis">
        <transform name="to_world">
            <rotate z="2" angle="90"/>
        </transform>
    </shape>
    <shape type="rectangle" id="scale_forms">
        <transform name="to_world">
            <scale value="2"/>
            <scale value="1, 2, 3"/>
            <scale y="0.5"/>
        </transform>
    </shape>
    <shape type="rectangle" id="matrix">
        <transform name="to_world">
            <scale value="2"/>
            <rotate y="1" angle="30"/>
            <matrix value="1 0 0 1  0 1 0 2  0 0 1 3  0 0 0 1"/>
        </transform>
    </shape>
    <shape type="rectangle" id="matrix3">
        <transform name="to_world">
            <matrix value="0 -1 0 1 0 0 0 0 1"/>
        </transform>
    </shape>
    <shape type="disk" id="lookat">
        <transform name="to_world">
            <lookat origin="1, 2, 3" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
    </shape>
    <shape type="disk" id="lookat_no_up">
        <transform name="to_world">
            <lookat origin="0, 0, 5" target="0, 0, 0"/>
        </transform>
    </shape>
    <shape type="cube" id="mirrored_flipped">
        <transform name="to_world">
            <scale x="-1"/>
        </transform>
        <boolean name="flip_normals" value="true"/>
    </shape>
</scene>
