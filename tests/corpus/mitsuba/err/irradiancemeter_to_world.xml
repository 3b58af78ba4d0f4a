<scene version="3.0.0">
    <shape type="rectangle">
        <sensor type="irradiancemeter">
            <transform name="to_world"><translate y="1"/></transform>
        </sensor>
    </shape>
</scene>
