<!-- Coincident rectangles (same plane, two materials), a slab 1e-5 thick, and a disk
     lying exactly on a floor: z-fighting may pick either surface, but nothing may be NaN. -->
<scene version="3.0.0">
    <integrator type="path"/>
    <sensor type="perspective"><float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 3, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film></sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.8, 0.2"/></bsdf></shape>
    <shape type="cube"><transform name="to_world"><scale x="0.5" y="0.00001" z="0.5"/><translate x="-0.8" y="0.3"/></transform>
        <bsdf type="dielectric"/></shape>
    <shape type="disk"><transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-90"/><translate x="0.8"/></transform>
        <bsdf type="diffuse"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate y="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter></shape>
</scene>
