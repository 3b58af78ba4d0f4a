#!/usr/bin/env python3
"""Render a Mitsuba 3 scene K times with independent seeds (for tests/pov_crosscheck.rs).

Usage: python pov_mitsuba_render.py SCENE.xml OUT_DIR K SPP [SEED0]

Writes into OUT_DIR:
  mean.exr   float32, mean of the K renders (seeds SEED0 .. SEED0+K-1, SPP samples each)
  var.exr    float32, variance of that mean: sample variance (ddof=1) over K, divided by K
  means.json {"channels": [...], "image_means": [[per channel] per render], "seconds": t}
Variant scalar_spectral. Exit status 0 on success; any error is printed and exits non-zero.
"""

import json
import sys
import time


def main():
    if len(sys.argv) not in (5, 6):
        raise SystemExit(__doc__)
    scene_path, out_dir, k, spp = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    seed0 = int(sys.argv[5]) if len(sys.argv) == 6 else 0
    import numpy as np
    import mitsuba as mi

    mi.set_variant("scalar_spectral")
    scene = mi.load_file(scene_path)
    t0 = time.perf_counter()
    imgs = []
    for s in range(seed0, seed0 + k):
        a = np.array(mi.render(scene, seed=s, spp=spp), dtype=np.float64)
        if a.ndim == 2:
            a = a[..., None]
        if not np.all(np.isfinite(a)):
            raise SystemExit(f"{scene_path}: seed {s} rendered non-finite values")
        imgs.append(a)
    seconds = time.perf_counter() - t0
    bmp = scene.sensors()[0].film().bitmap()
    channels = [bmp.struct_()[j].name for j in range(bmp.channel_count())]
    pf = str(bmp.pixel_format()).split(".")[-1]
    stack = np.stack(imgs)
    mean = stack.mean(axis=0)
    var = stack.var(axis=0, ddof=1) / k
    for name, arr in (("mean.exr", mean), ("var.exr", var)):
        bm = mi.Bitmap(np.ascontiguousarray(arr, dtype=np.float32), getattr(mi.Bitmap.PixelFormat, pf))
        bm.write(f"{out_dir}/{name}")
    with open(f"{out_dir}/means.json", "w") as f:
        json.dump(
            {
                "channels": channels,
                "image_means": stack.mean(axis=(1, 2)).tolist(),
                "seconds": seconds,
                "k": k,
                "spp": spp,
                "seed0": seed0,
            },
            f,
        )


if __name__ == "__main__":
    main()
