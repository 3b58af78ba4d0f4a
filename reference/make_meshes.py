#!/usr/bin/env python3
"""Write the OBJ meshes used by scenes/golden/obj-mesh.xml (deterministic, no dependencies).

  scenes/golden/meshes/icosphere.obj    unit icosphere, 2 subdivisions (162 v, 320 f), with
                                        per-vertex normals (v, vn, f a//a b//b c//c)
  scenes/golden/meshes/icosahedron.obj  unit icosahedron (12 v, 20 f) with texture
                                        coordinates but no normals (v, vt, f a/a b/b c/c)
"""
import math
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "scenes" / "golden" / "meshes"


def icosahedron():
    t = (1.0 + math.sqrt(5.0)) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
             (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
             (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
             (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
             (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [normalize(v) for v in verts]
    return verts, faces


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def subdivide(verts, faces):
    verts = list(verts)
    cache = {}

    def mid(a, b):
        key = (min(a, b), max(a, b))
        if key not in cache:
            m = normalize(tuple((verts[a][i] + verts[b][i]) / 2 for i in range(3)))
            verts.append(m)
            cache[key] = len(verts) - 1
        return cache[key]

    out = []
    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    return verts, out


def fmt(x):
    return f"{x:.6f}"


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    v, f = icosahedron()
    v2, f2 = subdivide(*subdivide(v, f))
    lines = ["# unit icosphere, 2 subdivisions, per-vertex normals (spektral golden scenes)"]
    lines += ["v " + " ".join(fmt(c) for c in p) for p in v2]
    lines += ["vn " + " ".join(fmt(c) for c in p) for p in v2]
    lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in f2]
    (OUT / "icosphere.obj").write_text("\n".join(lines) + "\n")

    lines = ["# unit icosahedron with texture coordinates, no normals (spektral golden scenes)"]
    lines += ["v " + " ".join(fmt(c) for c in p) for p in v]
    # spherical-ish uv, only to exercise the vt / f a/b syntax
    lines += [f"vt {fmt(0.5 + math.atan2(p[2], p[0]) / (2 * math.pi))} {fmt(0.5 + math.asin(p[1]) / math.pi)}"
              for p in v]
    lines += [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in f]
    (OUT / "icosahedron.obj").write_text("\n".join(lines) + "\n")
    print(f"wrote {OUT}/icosphere.obj ({len(v2)} v, {len(f2)} f), icosahedron.obj ({len(v)} v, {len(f)} f)")


if __name__ == "__main__":
    main()
