#!/usr/bin/env python3
"""Casts rays at scenes/golden/volumes/sdf-shapes.vol with Mitsuba 3 (scalar_spectral) and
writes what it finds to tests/corpus/sdfgrid-rays.json: per ray the origin, direction, and
for hits t, the geometric normal n and the shading normal, with smooth and analytic
normals. tests/shapes_sensors.rs checks spektral's sdfgrid against it ray for ray.

    /work/venv/bin/python tools/sdfgrid_rays.py
"""
import json
import math
import os
import random

import mitsuba as mi

mi.set_variant("scalar_spectral")
ROOT = os.path.join(os.path.dirname(__file__), "..")
VOL = os.path.join(ROOT, "scenes", "golden", "volumes", "sdf-shapes.vol")

rays = []
rng = random.Random(7)
for k in range(240):
    a = k * 0.7
    o = [0.5 + 1.8 * math.cos(a), 0.5 + 1.8 * math.sin(a), 0.5 + 1.4 * math.sin(k * 0.31)]
    # Aim at the torus, and at the sphere the grid boundary cuts open (near +x/+y).
    c = (0.5, 0.5, 0.5) if k % 3 else (0.86, 0.86, 0.5)
    t = [c[i] + 0.45 * (rng.random() - 0.5) for i in range(3)]
    d = [t[i] - o[i] for i in range(3)]
    n = math.sqrt(sum(x * x for x in d))
    rays.append((o, [x / n for x in d]))

out = {"mitsuba": mi.__version__, "vol": "scenes/golden/volumes/sdf-shapes.vol", "rays": []}
for mode in ["smooth", "analytic"]:
    scene = mi.load_dict({"type": "scene", "s": {"type": "sdfgrid", "filename": VOL, "normals": mode}})
    for o, d in rays:
        si = scene.ray_intersect(mi.Ray3f(o, d))
        r = {"normals": mode, "o": o, "d": d}
        if si.is_valid():
            r.update(t=float(si.t), n=[float(x) for x in si.n], ns=[float(x) for x in si.sh_frame.n])
        out["rays"].append(r)
def compact(x):
    # Nine significant digits round-trip a float32 (rays are float32 in both renderers).
    if isinstance(x, float):
        return float("%.9g" % x)
    if isinstance(x, list):
        return [compact(v) for v in x]
    if isinstance(x, dict):
        return {k: compact(v) for k, v in x.items()}
    return x


with open(os.path.join(ROOT, "tests", "corpus", "sdfgrid-rays.json"), "w") as f:
    json.dump(compact(out), f, separators=(",", ":"))
    f.write("\n")
print(sum("t" in r for r in out["rays"]), "hits of", len(out["rays"]))
