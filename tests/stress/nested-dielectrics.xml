<!-- Glass inside water: the interface between them has int_ior = glass, ext_ior = water.
     Stress: nested media, refraction both ways, total internal reflection. -->
<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="32"/></integrator>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0.5, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film></sensor>
    <emitter type="constant"><rgb name="radiance" value="0.9, 0.8, 0.6"/></emitter>
    <shape type="sphere"><float name="radius" value="1"/>
        <bsdf type="dielectric"><string name="int_ior" value="water"/><string name="ext_ior" value="air"/></bsdf></shape>
    <shape type="sphere"><float name="radius" value="0.5"/>
        <bsdf type="dielectric"><string name="int_ior" value="N-SF11"/><string name="ext_ior" value="water"/></bsdf></shape>
</scene>
