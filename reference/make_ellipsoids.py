#!/usr/bin/env python3
"""Writes the PLY tables of the ellipsoids golden scene, with the standard library only:

- ellipsoids/blobs.ply: binary little endian, 7 ellipsoids of Mitsuba's layout (x y z
  nx ny nz, one extra attribute `opacity_0`, scale_0..2 as logarithms, rot_0..3 a
  quaternion with the real part first, left unnormalised on purpose: Mitsuba normalises);
- ellipsoids/ring.ply: ASCII, 5 ellipsoids without extras, placed by the scene's to_world.

Run from the repository root: python3 reference/make_ellipsoids.py
"""
import math
import struct

D = "scenes/golden/ellipsoids/"
FIRST = ["x", "y", "z", "nx", "ny", "nz"]
LAST = ["scale_0", "scale_1", "scale_2", "rot_0", "rot_1", "rot_2", "rot_3"]


def quat(axis, angle, length=1.0):
    n = math.sqrt(sum(a * a for a in axis))
    s = math.sin(angle / 2) / n
    return [length * math.cos(angle / 2)] + [length * a * s for a in axis]


def header(fmt, count, extras):
    lines = ["ply", f"format {fmt} 1.0", f"element vertex {count}"]
    lines += [f"property float {name}" for name in FIRST + extras + LAST]
    return ("\n".join(lines + ["end_header"]) + "\n").encode()


def blobs():
    rows = []
    for i in range(7):
        a = 2 * math.pi * i / 7
        centre = [0.55 * math.cos(a), 0.12 * math.sin(3 * a), 0.55 * math.sin(a)]
        scales = [0.08 + 0.02 * i, 0.05, 0.03 + 0.01 * (i % 3)]
        q = quat([math.sin(a), 1.0, 0.3 * i], 0.4 + 0.5 * i, length=1.0 + 0.3 * i)
        rows.append(centre + [0, 0, 0] + [0.5] + [math.log(s) for s in scales] + q)
    with open(D + "blobs.ply", "wb") as f:
        f.write(header("binary_little_endian", len(rows), ["opacity_0"]))
        for r in rows:
            f.write(struct.pack("<14f", *r))


def ring():
    rows = []
    for i in range(5):
        a = 2 * math.pi * (i + 0.5) / 5
        centre = [math.cos(a), 0.0, math.sin(a)]
        scales = [0.25, 0.12, 0.12]
        q = quat([0, 1, 0], -a)
        rows.append(centre + [0, 0, 0] + [math.log(s) for s in scales] + q)
    with open(D + "ring.ply", "wb") as f:
        f.write(header("ascii", len(rows), []))
        for r in rows:
            f.write((" ".join(f"{v:.7g}" for v in r) + "\n").encode())


if __name__ == "__main__":
    blobs()
    ring()
