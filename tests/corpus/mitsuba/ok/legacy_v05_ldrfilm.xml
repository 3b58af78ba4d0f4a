<?xml version="1.0"?>
<!-- In the style of a Mitsuba 0.5 tutorial scene: an ldrfilm with gamma tonemapping and a
     PNG file format, a luminance-with-alpha pixel format, a Mitsuba 0.5 lookAt camera. -->
<scene version="0.5.0">
	<integrator type="direct"/>
	<sensor type="perspective">
		<float name="fov" value="45"/>
		<transform name="toWorld">
			<lookAt origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/>
		</transform>
		<sampler type="independent">
			<integer name="sampleCount" value="16"/>
		</sampler>
		<film type="ldrfilm">
			<integer name="width" value="40"/>
			<integer name="height" value="30"/>
			<string name="fileFormat" value="png"/>
			<string name="pixelFormat" value="luminanceAlpha"/>
			<string name="tonemapMethod" value="gamma"/>
			<float name="gamma" value="-1"/>
			<float name="exposure" value="0.5"/>
			<boolean name="banner" value="false"/>
			<rfilter type="box"/>
		</film>
	</sensor>
	<shape type="sphere">
		<bsdf type="diffuse">
			<srgb name="reflectance" value="#6080a0"/>
		</bsdf>
	</shape>
	<emitter type="constant"/>
</scene>
