#!/usr/bin/env python3
"""Writes scenes/golden/meshes/attributes.ply for the mesh-attribute golden scene, from
icosphere.obj, with the standard library only: ASCII PLY with positions and normals, a
per-vertex colour (color_0..2, floats in [0, 1], smooth in the position), a per-face colour
(color_0..2, floats, one flat colour per triangle) and a per-face weight (weight_0). Mitsuba
names them vertex_color, face_color and face_weight.

Run from the repository root: python3 reference/make_attribute_mesh.py
"""
import math

D = "scenes/golden/meshes/"


def main():
    v, vn, faces = [], [], []
    for line in open(D + "icosphere.obj"):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            v.append(tuple(map(float, w[1:4])))
        elif w[0] == "vn":
            vn.append(tuple(map(float, w[1:4])))
        elif w[0] == "f":
            faces.append([int(c.split("/")[0]) - 1 for c in w[1:]])
    assert len(vn) == len(v)

    def vcol(p):
        x, y, z = p
        return (0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 - 0.5 * z)

    out = [
        "ply",
        "format ascii 1.0",
        "comment spektral golden mesh with attributes (reference/make_attribute_mesh.py)",
        f"element vertex {len(v)}",
        "property float x", "property float y", "property float z",
        "property float nx", "property float ny", "property float nz",
        "property float color_0", "property float color_1", "property float color_2",
        f"element face {len(faces)}",
        "property list uchar int vertex_indices",
        "property float color_0", "property float color_1", "property float color_2",
        "property float weight_0",
        "end_header",
    ]
    for p, n in zip(v, vn):
        c = vcol(p)
        out.append(" ".join(f"{x:.6f}" for x in (*p, *n, *c)))
    for i, f in enumerate(faces):
        # flat colours on a few bands, a weight that alternates between triangles
        cz = sum(v[k][1] for k in f) / 3.0
        band = int(math.floor((cz + 1.0) * 3.0)) % 3
        col = [(0.9, 0.2, 0.1), (0.1, 0.7, 0.3), (0.2, 0.3, 0.9)][band]
        weight = 0.15 if i % 2 == 0 else 0.85
        out.append(f"3 {f[0]} {f[1]} {f[2]} " + " ".join(f"{x:.6f}" for x in (*col, weight)))
    with open(D + "attributes.ply", "w") as fh:
        fh.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
