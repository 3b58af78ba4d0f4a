<scene version="3.0.0">
    <integrator type="depth">
        <integer name="max_depth" value="3"/>
    </integrator>
</scene>
