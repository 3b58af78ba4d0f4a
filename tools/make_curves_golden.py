#!/usr/bin/env python3
"""Writes the curve files of the golden scenes curves-linear and curves-bspline
(scenes/golden/curves/): deterministic, no dependencies. Run from the repository root."""

import math
from pathlib import Path

OUT = Path("scenes/golden/curves")


def fmt(p, r):
    return " ".join(f"{v:.6f}" for v in (*p, r))


def strands():
    """A tuft of wavy strands rising from a line on the floor, thinning to the tip."""
    curves = []
    for i in range(9):
        x0 = -0.8 + 0.2 * i
        z0 = 0.15 * math.sin(1.7 * i)
        pts = []
        for k in range(10):
            s = k / 9
            x = x0 + 0.25 * s * s * math.cos(0.9 * i) + 0.04 * math.sin(6 * s + i)
            y = -0.6 + 1.3 * s
            z = z0 + 0.3 * s * s * math.sin(0.9 * i + 1)
            pts.append(((x, y, z), 0.035 * (1 - 0.7 * s)))
        curves.append(pts)
    return curves


def bent_tube():
    """A thick open tube bent into a hook, its radius swelling in the middle."""
    pts = []
    for k in range(9):
        a = math.pi * 1.3 * k / 8
        x = 0.7 * math.cos(a) - 0.1
        y = 0.5 * math.sin(a) - 0.1
        z = 0.25 * (k / 8 - 0.5)
        r = 0.12 + 0.1 * math.sin(math.pi * k / 8)
        pts.append(((x, y, z), r))
    return [pts]


def write(name, curves):
    lines = []
    for c in curves:
        lines += [fmt(p, r) for p, r in c]
        lines.append("")
    (OUT / name).write_text("\n".join(lines))


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    write("strands.txt", strands())
    write("hook.txt", bent_tube())
    # A polyline with sharp joints and unequal radii (joints and end caps are spheres).
    write("zigzag.txt", [[((-0.9, 0.55, 0.0), 0.05), ((-0.5, 0.85, 0.1), 0.09),
                          ((-0.1, 0.5, 0.0), 0.04), ((0.3, 0.9, -0.1), 0.1),
                          ((0.7, 0.6, 0.0), 0.06)]])
