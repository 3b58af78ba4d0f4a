<scene version="3.0.0">
    <sensor type="perspective">
        <string name="focal_length" value="28mm"/>
        <string name="fov_axis" value="y"/>
    </sensor>
</scene>
