<scene version="3.0.0">
    <sensor type="batch">
        <sensor type="perspective"/>
        <shape type="sphere"/>
    </sensor>
</scene>
