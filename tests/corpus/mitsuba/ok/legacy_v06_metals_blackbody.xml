<?xml version="1.0" encoding="utf-8"?>
<!-- In the style of a Mitsuba 0.6 export (rendering-resources era): conductors with an
     outside index extEta (1: dropped; 1.33: divided into the RGB eta and k), and emitters
     with the 0.6 <blackbody> element (temperature with and without a K). -->
<scene version="0.6.0">
	<sensor type="perspective">
		<float name="fov" value="40"/>
		<transform name="toWorld">
			<lookAt origin="0, 2, 6" target="0, 0.5, 0" up="0, 1, 0"/>
		</transform>
		<film type="hdrfilm">
			<integer name="width" value="32"/>
			<integer name="height" value="24"/>
			<boolean name="banner" value="false"/>
		</film>
	</sensor>
	<bsdf type="roughconductor" id="Handle">
		<float name="alpha" value="0.2"/>
		<string name="distribution" value="ggx"/>
		<rgb name="specularReflectance" value="1, 1, 1"/>
		<float name="extEta" value="1"/>
		<rgb name="eta" value="0.2, 0.9, 1.1"/>
		<rgb name="k" value="3.9, 2.4, 2.1"/>
	</bsdf>
	<bsdf type="conductor" id="UnderWater">
		<float name="extEta" value="1.33"/>
		<float name="eta" value="1.33"/>
		<rgb name="k" value="2.66, 1.33, 0.665"/>
	</bsdf>
	<shape type="sphere">
		<point name="center" x="-1" y="0.5" z="0"/>
		<float name="radius" value="0.5"/>
		<ref id="Handle"/>
	</shape>
	<shape type="sphere">
		<point name="center" x="1" y="0.5" z="0"/>
		<float name="radius" value="0.5"/>
		<ref id="UnderWater"/>
	</shape>
	<shape type="sphere">
		<point name="center" x="0" y="3" z="0"/>
		<float name="radius" value="0.3"/>
		<emitter type="area">
			<blackbody name="radiance" temperature="4500K"/>
		</emitter>
	</shape>
	<emitter type="constant">
		<blackbody name="radiance" temperature="6500"/>
	</emitter>
</scene>
