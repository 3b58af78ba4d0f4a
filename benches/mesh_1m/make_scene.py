#!/usr/bin/env python3
"""Issue 4's benchmark scene: a displaced sphere of about one million triangles (a binary
little-endian PLY with normals, ~30 MB, generated here and not committed) on a floor under
a rectangular area light, 128 x 128 at 16 spp. Standard library only.

    python3 benches/mesh_1m/make_scene.py [OUT_DIR]   (default: target/bench-mesh-1m)
"""
import math
import os
import struct
import sys
from array import array

N_THETA = 500  # rings; triangles = 2 * N_THETA * N_PHI
N_PHI = 1000


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "target/bench-mesh-1m"
    os.makedirs(out, exist_ok=True)
    pos = array("f")
    nrm = array("f")
    for i in range(N_THETA + 1):
        th = math.pi * i / N_THETA
        for j in range(N_PHI + 1):
            ph = 2 * math.pi * j / N_PHI
            n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            r = 1.0 + 0.04 * math.sin(9 * th) * math.cos(13 * ph)
            pos.extend(r * c for c in n)
            nrm.extend(n)
    nv = len(pos) // 3
    faces = array("i")
    row = N_PHI + 1
    for i in range(N_THETA):
        for j in range(N_PHI):
            a, b = i * row + j, i * row + j + 1
            c, d = a + row, b + row
            faces.extend((3, a, c, b, 3, b, c, d))
    nf = len(faces) // 4
    hdr = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        f"element face {nf}\nproperty list uchar int vertex_indices\nend_header\n"
    )
    with open(os.path.join(out, "blob.ply"), "wb") as f:
        f.write(hdr.encode())
        vb = array("f")
        for k in range(nv):
            vb.extend(pos[3 * k : 3 * k + 3])
            vb.extend(nrm[3 * k : 3 * k + 3])
        if sys.byteorder != "little":
            vb.byteswap()
        f.write(vb.tobytes())
        fb = bytearray()
        for k in range(nf):
            fb += struct.pack("<B3i", 3, faces[4 * k + 1], faces[4 * k + 2], faces[4 * k + 3])
        f.write(fb)
    with open(os.path.join(out, "scene.xml"), "w") as f:
        f.write(SCENE)
    print(f"{out}/blob.ply: {nv} vertices, {nf} triangles; {out}/scene.xml")


SCENE = """<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="5"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.5, 4.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="ply">
        <string name="filename" value="blob.ply"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/><translate y="-1.05"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.8"/><rotate x="1" angle="90"/><translate x="-0.5" y="2.5" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
</scene>
"""

if __name__ == "__main__":
    main()
