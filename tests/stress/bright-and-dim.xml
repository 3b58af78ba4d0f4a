<!-- Two emitters a million times apart in radiance, and a 1 nm band light next to FL11. -->
<scene version="3.0.0">
    <integrator type="path"/>
    <sensor type="perspective"><float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0, 1, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film></sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"/></shape>
    <shape type="sphere"><point name="center" x="-1" y="0" z="0"/><float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="1e6, 1e6, 1e6"/></emitter></shape>
    <shape type="sphere"><point name="center" x="1" y="0" z="0"/><float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="1, 1, 1"/></emitter></shape>
    <shape type="sphere"><point name="center" x="0" y="0.8" z="-1"/><float name="radius" value="0.2"/>
        <emitter type="area"><spectrum name="radiance" value="549.5:100, 550.5:100"/></emitter></shape>
    <shape type="sphere"><point name="center" x="0" y="-0.5" z="1"/><float name="radius" value="0.2"/>
        <emitter type="area"><spectrum name="radiance" value="cie:FL11"/></emitter></shape>
</scene>
