<scene version="3.0.0">
    <integrator type="aov">
        <integrator type="path"/>
    </integrator>
</scene>
