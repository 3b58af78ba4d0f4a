<?xml version="1.0" encoding="utf-8"?>
<!--
  Golden: the `volume` texture (a volume read at the surface point's world position).
  Left: a diffuse sphere whose reflectance is an RGB gridvolume (4x4x4, trilinear, clamp)
  stretched over the sphere's box and turned, so the colour varies through the sphere.
  Right: a rough aluminium cube whose roughness (a one-number `eval_1`) is a one-channel
  density gridvolume (nearest, wrap repeat, scaled down: a rough blob with a smooth hole).
  Floor: a diffuse reflectance given as an RGB constvolume.
  Area light above, dim constant environment.
-->
<scene version="3.0.0">
    <default name="spp" value="64"/>

    <integrator type="path">
        <integer name="max_depth" value="4"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world">
            <lookat origin="0.3, 1.6, 5" target="0.3, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <rfilter type="box"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <emitter type="constant">
        <rgb name="radiance" value="0.2"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.3"/>
            <lookat origin="0.2, 3.2, 1.2" target="0.2, 0, 0" up="0, 0, 1"/>
        </transform>
        <emitter type="area">
            <rgb name="radiance" value="5"/>
        </emitter>
    </shape>

    <shape type="rectangle">
        <transform name="to_world">
            <scale value="6"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="volume" name="reflectance">
                <volume type="constvolume" name="volume">
                    <rgb name="value" value="0.25, 0.45, 0.35"/>
                </volume>
            </texture>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-0.9" y="0" z="0"/>
        <float name="radius" value="1"/>
        <bsdf type="diffuse">
            <texture type="volume" name="reflectance">
                <volume type="gridvolume" name="volume">
                    <string name="filename" value="volumes/albedo-rgb.vol"/>
                    <transform name="to_world">
                        <translate x="-0.5" y="-0.5" z="-0.5"/>
                        <rotate y="1" angle="30"/>
                        <scale value="2"/>
                        <translate x="-0.9"/>
                    </transform>
                </volume>
            </texture>
        </bsdf>
    </shape>

    <shape type="cube">
        <transform name="to_world">
            <scale value="0.75"/>
            <rotate y="1" angle="25"/>
            <translate x="1.4" y="-0.25" z="0.2"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Al"/>
            <texture type="volume" name="alpha">
                <volume type="gridvolume" name="volume">
                    <string name="filename" value="volumes/density.vol"/>
                    <string name="filter_type" value="nearest"/>
                    <string name="wrap_mode" value="repeat"/>
                    <transform name="to_world">
                        <scale value="0.9"/>
                        <translate x="1.0" y="-0.63" z="-0.31"/>
                    </transform>
                </volume>
            </texture>
        </bsdf>
    </shape>
</scene>
