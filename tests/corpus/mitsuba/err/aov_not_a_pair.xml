<scene version="3.0.0">
    <integrator type="aov">
        <string name="aovs" value="dd:depth, normals sh_normal"/>
    </integrator>
</scene>
