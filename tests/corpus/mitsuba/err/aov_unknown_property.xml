<scene version="3.0.0">
    <integrator type="aov">
        <string name="aovs" value="dd:depth"/>
        <integer name="max_depth" value="4"/>
    </integrator>
</scene>
