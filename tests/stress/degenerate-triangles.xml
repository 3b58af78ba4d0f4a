<!-- A mesh with zero-area, repeated-vertex, collinear and 1e-20 sliver triangles. -->
<scene version="3.0.0">
    <integrator type="path"/>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0.4, 0.4, 3" target="0.4, 0.4, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film></sensor>
    <emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
    <shape type="obj"><string name="filename" value="degenerate-mesh.obj"/>
        <bsdf type="twosided"><bsdf type="diffuse"/></bsdf></shape>
</scene>
