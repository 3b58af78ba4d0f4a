<scene version="3.0.0">
    <integrator type="aov">
        <string name="aovs" value="dd:depth, b:boundary_test"/>
    </integrator>
</scene>
