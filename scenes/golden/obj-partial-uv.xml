<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: an OBJ where some faces have texture coordinates and some have none (a board and
  a tag unwrapped, a third object not). The faces with `vt` keep their uvs, so the
  checkerboard lies on the board and the tag as Mitsuba maps it. (Mitsuba 3.9.1 leaves the
  uvs of the untextured faces unwritten; they sit behind the camera here, where no ray
  reads them.)
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="3"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0.3, 0.4, 3" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <shape type="obj">
        <string name="filename" value="meshes/partly-textured.obj"/>
        <bsdf type="twosided">
            <bsdf type="diffuse">
                <texture type="checkerboard" name="reflectance">
                    <rgb name="color0" value="0.1, 0.15, 0.6"/>
                    <rgb name="color1" value="0.85, 0.8, 0.3"/>
                    <transform name="to_uv">
                        <scale x="3" y="2"/>
                    </transform>
                </texture>
            </bsdf>
        </bsdf>
    </shape>

    <emitter type="constant">
        <rgb name="radiance" value="0.6, 0.6, 0.6"/>
    </emitter>
    <emitter type="point">
        <point name="position" value="1.5, 2, 3"/>
        <rgb name="intensity" value="6, 6, 6"/>
    </emitter>
</scene>
