<scene version="3.0.0">
    <!-- No integrator, sensor, film or sampler: Mitsuba's defaults. Shapes without bsdf. -->
    <shape type="sphere"/>
    <shape type="disk">
        <emitter type="area"/>
    </shape>
    <bsdf type="diffuse"/>
</scene>
