#!/usr/bin/env python3
"""Writes scenes/golden/volumes/sdf-shapes.vol, the SDF grid of scenes/golden/sdfgrid.xml.

A Mitsuba grid volume (the bytes "VOL", version 3, type 1 = float32, nx ny nz, 1 channel,
a bounding box of six floats, then nx*ny*nz float32 values, x fastest) sampled at the
vertices of a 24^3 grid over the unit cube: the union (minimum) of the signed distances
to a tilted torus in the middle and to a sphere whose centre lies near the grid's +x/+y
edge, so that the grid boundary cuts it open. Standard library only; deterministic.
"""
import math
import os
import struct

N = 24


def torus(p):
    # Centre (0.5, 0.5, 0.5), axis tilted 30 degrees about x; radii 0.27 and 0.1.
    x, y, z = p[0] - 0.5, p[1] - 0.5, p[2] - 0.5
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    y, z = c * y - s * z, s * y + c * z
    q = math.hypot(x, z) - 0.27
    return math.hypot(q, y) - 0.1


def sphere(p):
    return math.dist(p, (0.86, 0.86, 0.5)) - 0.2


def main():
    values = []
    for k in range(N):
        for j in range(N):
            for i in range(N):
                p = (i / (N - 1), j / (N - 1), k / (N - 1))
                values.append(min(torus(p), sphere(p)))
    out = os.path.join(os.path.dirname(__file__), "..", "scenes", "golden", "volumes", "sdf-shapes.vol")
    with open(out, "wb") as f:
        f.write(b"VOL" + bytes([3]))
        f.write(struct.pack("<5i", 1, N, N, N, 1))
        f.write(struct.pack("<6f", 0, 0, 0, 1, 1, 1))
        f.write(struct.pack("<%df" % len(values), *values))


if __name__ == "__main__":
    main()
