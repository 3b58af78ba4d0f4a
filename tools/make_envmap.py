#!/usr/bin/env python3
"""Write scenes/golden/textures/sky-test.exr: a small procedural latitude-longitude
environment map (64x32, linear RGB, float32) for the envmap golden scene.

It is deliberately asymmetric, so a wrong orientation (a mirror, a flip, a quarter turn, a
half-texel shift) shows: a blue-to-white sky over a brown ground, a warm "sun" at
u = 0.30, v = 0.28 (in Mitsuba's convention: phi = 2 pi u from -z toward +x, theta = pi v
from +y), a green square at u = 0.70, v = 0.40, and a red stripe across the seam (u = 0).

    /work/venv/bin/python tools/make_envmap.py    (needs numpy and mitsuba, for the EXR writer)
"""

from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "scenes" / "golden" / "textures" / "sky-test.exr"
W, H = 64, 32


def image():
    u = (np.arange(W) + 0.5) / W
    v = np.arange(H) / (H - 1)  # Mitsuba puts rows on a grid from pole to pole
    uu, vv = np.meshgrid(u, v)
    img = np.zeros((H, W, 3), np.float32)
    sky = vv < 0.5
    t = np.clip(vv / 0.5, 0, 1)
    img[sky] = (np.stack([0.3 + 0.7 * t, 0.5 + 0.5 * t, np.ones_like(t)], -1) * 0.8)[sky]
    img[~sky] = np.array([0.25, 0.15, 0.08])
    du = np.minimum(np.abs(uu - 0.30), 1 - np.abs(uu - 0.30))
    sun = np.exp(-((du / 0.03) ** 2 + ((vv - 0.28) / 0.05) ** 2))
    img += sun[..., None] * np.array([12.0, 8.0, 4.0])
    green = (np.abs(uu - 0.70) < 0.06) & (np.abs(vv - 0.40) < 0.08)
    img[green] = np.array([0.1, 1.5, 0.2])
    seam = (np.minimum(uu, 1 - uu) < 0.03) & (vv > 0.15) & (vv < 0.85)
    img[seam] = np.array([2.0, 0.1, 0.1])
    return img.astype(np.float32)


def main():
    import mitsuba as mi

    mi.set_variant("scalar_rgb")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    bmp = mi.Bitmap(image(), mi.Bitmap.PixelFormat.RGB)
    bmp.write(str(OUT))
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
