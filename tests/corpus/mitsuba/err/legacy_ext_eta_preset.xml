<!-- A 0.6 conductor by preset name with an outside index other than 1: the preset's curves
     cannot be divided in the file, so the property stays and is reported. -->
<scene version="0.6.0">
	<shape type="sphere">
		<bsdf type="conductor">
			<string name="material" value="Au"/>
			<float name="extEta" value="1.33"/>
		</bsdf>
	</shape>
</scene>
