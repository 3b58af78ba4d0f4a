<scene version="3.0.0">
<bsdf type="blendbsdf" id="f30"><float name="weight" value="0.5"/><ref id="f29"/><ref id="f29"/></bsdf>
<bsdf type="blendbsdf" id="f29"><float name="weight" value="0.5"/><ref id="f28"/><ref id="f28"/></bsdf>
<bsdf type="blendbsdf" id="f28"><float name="weight" value="0.5"/><ref id="f27"/><ref id="f27"/></bsdf>
<bsdf type="blendbsdf" id="f27"><float name="weight" value="0.5"/><ref id="f26"/><ref id="f26"/></bsdf>
<bsdf type="blendbsdf" id="f26"><float name="weight" value="0.5"/><ref id="f25"/><ref id="f25"/></bsdf>
<bsdf type="blendbsdf" id="f25"><float name="weight" value="0.5"/><ref id="f24"/><ref id="f24"/></bsdf>
<bsdf type="blendbsdf" id="f24"><float name="weight" value="0.5"/><ref id="f23"/><ref id="f23"/></bsdf>
<bsdf type="blendbsdf" id="f23"><float name="weight" value="0.5"/><ref id="f22"/><ref id="f22"/></bsdf>
<bsdf type="blendbsdf" id="f22"><float name="weight" value="0.5"/><ref id="f21"/><ref id="f21"/></bsdf>
<bsdf type="blendbsdf" id="f21"><float name="weight" value="0.5"/><ref id="f20"/><ref id="f20"/></bsdf>
<bsdf type="blendbsdf" id="f20"><float name="weight" value="0.5"/><ref id="f19"/><ref id="f19"/></bsdf>
<bsdf type="blendbsdf" id="f19"><float name="weight" value="0.5"/><ref id="f18"/><ref id="f18"/></bsdf>
<bsdf type="blendbsdf" id="f18"><float name="weight" value="0.5"/><ref id="f17"/><ref id="f17"/></bsdf>
<bsdf type="blendbsdf" id="f17"><float name="weight" value="0.5"/><ref id="f16"/><ref id="f16"/></bsdf>
<bsdf type="blendbsdf" id="f16"><float name="weight" value="0.5"/><ref id="f15"/><ref id="f15"/></bsdf>
<bsdf type="blendbsdf" id="f15"><float name="weight" value="0.5"/><ref id="f14"/><ref id="f14"/></bsdf>
<bsdf type="blendbsdf" id="f14"><float name="weight" value="0.5"/><ref id="f13"/><ref id="f13"/></bsdf>
<bsdf type="blendbsdf" id="f13"><float name="weight" value="0.5"/><ref id="f12"/><ref id="f12"/></bsdf>
<bsdf type="blendbsdf" id="f12"><float name="weight" value="0.5"/><ref id="f11"/><ref id="f11"/></bsdf>
<bsdf type="blendbsdf" id="f11"><float name="weight" value="0.5"/><ref id="f10"/><ref id="f10"/></bsdf>
<bsdf type="blendbsdf" id="f10"><float name="weight" value="0.5"/><ref id="f9"/><ref id="f9"/></bsdf>
<bsdf type="blendbsdf" id="f9"><float name="weight" value="0.5"/><ref id="f8"/><ref id="f8"/></bsdf>
<bsdf type="blendbsdf" id="f8"><float name="weight" value="0.5"/><ref id="f7"/><ref id="f7"/></bsdf>
<bsdf type="blendbsdf" id="f7"><float name="weight" value="0.5"/><ref id="f6"/><ref id="f6"/></bsdf>
<bsdf type="blendbsdf" id="f6"><float name="weight" value="0.5"/><ref id="f5"/><ref id="f5"/></bsdf>
<bsdf type="blendbsdf" id="f5"><float name="weight" value="0.5"/><ref id="f4"/><ref id="f4"/></bsdf>
<bsdf type="blendbsdf" id="f4"><float name="weight" value="0.5"/><ref id="f3"/><ref id="f3"/></bsdf>
<bsdf type="blendbsdf" id="f3"><float name="weight" value="0.5"/><ref id="f2"/><ref id="f2"/></bsdf>
<bsdf type="blendbsdf" id="f2"><float name="weight" value="0.5"/><ref id="f1"/><ref id="f1"/></bsdf>
<bsdf type="blendbsdf" id="f1"><float name="weight" value="0.5"/><ref id="f0"/><ref id="f0"/></bsdf>
<bsdf type="diffuse" id="f0"/>
<shape type="sphere"><ref id="f30"/></shape></scene>
