<scene version="3.0.0">
    <integrator type="aov">
        <string name="aovs" value="dd:depth"/>
        <integrator type="path"/>
        <integrator type="ptracer"/>
    </integrator>
</scene>
