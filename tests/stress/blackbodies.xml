<!-- Blackbody emitters from 1000 K to 20000 K side by side. -->
<scene version="3.0.0">
    <integrator type="path"/>
    <sensor type="perspective"><float name="fov" value="60"/>
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="16"/></film></sensor>
    <shape type="sphere"><point name="center" x="-3" y="0" z="0"/><float name="radius" value="0.4"/>
        <emitter type="area"><spectrum name="radiance" type="blackbody"><float name="temperature" value="1000"/></spectrum></emitter></shape>
    <shape type="sphere"><point name="center" x="-1" y="0" z="0"/><float name="radius" value="0.4"/>
        <emitter type="area"><spectrum name="radiance" type="blackbody"><float name="temperature" value="3000"/></spectrum></emitter></shape>
    <shape type="sphere"><point name="center" x="1" y="0" z="0"/><float name="radius" value="0.4"/>
        <emitter type="area"><spectrum name="radiance" type="blackbody"><float name="temperature" value="6500"/></spectrum></emitter></shape>
    <shape type="sphere"><point name="center" x="3" y="0" z="0"/><float name="radius" value="0.4"/>
        <emitter type="area"><spectrum name="radiance" type="blackbody"><float name="temperature" value="20000"/></spectrum></emitter></shape>
</scene>
