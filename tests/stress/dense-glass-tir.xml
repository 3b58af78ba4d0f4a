<!-- A cube of n = 1.9 glass seen edge-on: most internal paths are totally reflected. -->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="64"/></integrator>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="3, 2, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film></sensor>
    <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
    <shape type="cube"><bsdf type="dielectric"><float name="int_ior" value="1.9"/></bsdf></shape>
</scene>
