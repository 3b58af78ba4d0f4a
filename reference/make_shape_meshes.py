#!/usr/bin/env python3
"""Writes the PLY and .serialized meshes of the shape golden scenes from the OBJ meshes in
scenes/golden/meshes (made by make_meshes.py), with the standard library only:

- icosphere.ply: binary little endian, positions + normals (from icosphere.obj), and a
  per-vertex colour and a per-face weight (mesh attributes, unused by the render);
- icosahedron-be.ply: binary big endian, positions + texture coordinates (s, t), doubles;
- icosahedron-ascii.ply: ASCII, positions only (vertex normals are computed on load);
- shapes.serialized: format version 4, mesh 0 the icosahedron (single precision, uvs),
  mesh 1 the icosphere (double precision, normals);
- shapes-v3.serialized: version 3 (no names, u32 offsets), the icosphere only.

Run from the repository root: python3 reference/make_shape_meshes.py
"""
import struct
import zlib

D = "scenes/golden/meshes/"


def read_obj(path):
    v, vt, vn, faces = [], [], [], []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            v.append(tuple(map(float, w[1:4])))
        elif w[0] == "vt":
            vt.append(tuple(map(float, w[1:3])))
        elif w[0] == "vn":
            vn.append(tuple(map(float, w[1:4])))
        elif w[0] == "f":
            faces.append([int(c.split("/")[0]) - 1 for c in w[1:]])
    # the OBJs share indices between v, vt and vn
    return v, (vt if len(vt) == len(v) else None), (vn if len(vn) == len(v) else None), faces


def ply_binary(path, endian, v, faces, normals=None, uvs=None, fmt="f", extras=False):
    tag = "little" if endian == "<" else "big"
    ty = {"f": "float", "d": "double"}[fmt]
    hdr = [f"ply", f"format binary_{tag}_endian 1.0", "comment spektral golden mesh",
           f"element vertex {len(v)}"]
    hdr += [f"property {ty} {c}" for c in "xyz"]
    if normals:
        hdr += [f"property {ty} {c}" for c in ("nx", "ny", "nz")]
    if uvs:
        hdr += [f"property {ty} s", f"property {ty} t"]
    if extras:
        hdr += ["property uchar red", "property uchar green", "property uchar blue"]
    hdr += [f"element face {len(faces)}", "property list uchar int vertex_indices"]
    if extras:
        hdr += ["property float weight_0"]
    hdr += ["end_header"]
    out = bytearray(("\n".join(hdr) + "\n").encode())
    for i, p in enumerate(v):
        vals = list(p) + (list(normals[i]) if normals else []) + (list(uvs[i]) if uvs else [])
        out += struct.pack(endian + fmt * len(vals), *vals)
        if extras:
            out += struct.pack("3B", (37 * i) % 256, (91 * i) % 256, (53 * i) % 256)
    for k, f in enumerate(faces):
        out += struct.pack(endian + "B3i", 3, *f)
        if extras:
            out += struct.pack(endian + "f", k / len(faces))
    open(path, "wb").write(out)


def ply_ascii(path, v, faces):
    lines = ["ply", "format ascii 1.0", f"element vertex {len(v)}", "property float x",
             "property float y", "property float z", f"element face {len(faces)}",
             "property list uchar int vertex_indices", "end_header"]
    lines += ["%.6f %.6f %.6f" % p for p in v]
    lines += ["3 %d %d %d" % tuple(f) for f in faces]
    open(path, "w").write("\n".join(lines) + "\n")


def serialized_mesh(version, v, faces, normals=None, uvs=None, double=False, name=b"mesh"):
    flags = (0x2000 if double else 0x1000) | (1 if normals else 0) | (2 if uvs else 0)
    f = "d" if double else "f"
    raw = struct.pack("<I", flags) + (name + b"\0" if version == 4 else b"")
    raw += struct.pack("<QQ", len(v), len(faces))
    raw += b"".join(struct.pack("<3" + f, *p) for p in v)
    if normals:
        raw += b"".join(struct.pack("<3" + f, *n) for n in normals)
    if uvs:
        raw += b"".join(struct.pack("<2" + f, *t) for t in uvs)
    raw += b"".join(struct.pack("<3I", *t) for t in faces)
    return struct.pack("<HH", 0x041C, version) + zlib.compress(raw)


def main():
    sv, _, sn, sf = read_obj(D + "icosphere.obj")
    hv, ht, _, hf = read_obj(D + "icosahedron.obj")
    ply_binary(D + "icosphere.ply", "<", sv, sf, normals=sn, extras=True)
    ply_binary(D + "icosahedron-be.ply", ">", hv, hf, uvs=ht, fmt="d")
    ply_ascii(D + "icosahedron-ascii.ply", hv, hf)
    a = serialized_mesh(4, hv, hf, uvs=ht, name=b"icosahedron")
    b = serialized_mesh(4, sv, sf, normals=sn, double=True, name=b"icosphere")
    open(D + "shapes.serialized", "wb").write(
        a + b + struct.pack("<QQI", 0, len(a), 2))
    c = serialized_mesh(3, sv, sf, normals=sn)
    open(D + "shapes-v3.serialized", "wb").write(c + struct.pack("<II", 0, 1))


if __name__ == "__main__":
    main()
