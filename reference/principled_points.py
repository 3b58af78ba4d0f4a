#!/usr/bin/env python3
"""Point values of Mitsuba 3.9.1's `principled` and `principledthin` BSDFs (scalar_spectral):
eval (four wavelengths) and pdf for fixed parameter sets and direction pairs, written to
reference/principled_points.json for tests/principled.rs.

    /work/venv/bin/python reference/principled_points.py
"""
import json
import math
import random
from pathlib import Path

import mitsuba as mi

mi.set_variant("scalar_spectral")
HERE = Path(__file__).resolve().parent

# A measured-like base colour, inside 400-700 nm (spektral: a pointwise spectrum, the same
# linear interpolation).
BASE = [(400.0, 0.2), (480.0, 0.65), (560.0, 0.8), (640.0, 0.35), (700.0, 0.5)]
WAVELENGTHS = [430.0, 505.0, 590.0, 665.0]

PRINCIPLED = [
    {},
    {"metallic": 0.7, "specular": 0.6, "roughness": 0.2, "spec_tint": 0.4, "anisotropic": 0.5,
     "sheen": 0.3, "sheen_tint": 0.2, "clearcoat": 0.6, "clearcoat_gloss": 0.3, "spec_trans": 0.4},
    {"spec_trans": 0.8, "eta": 1.33, "roughness": 0.2},
    {"flatness": 0.5, "roughness": 0.8, "sheen": 1.0},
    {"roughness": 0.15, "anisotropic": 0.8, "metallic": 0.1, "clearcoat": 0.9, "sheen": 0.2,
     "specular": 0.7},
    {"roughness": 0.15, "anisotropic": 0.2, "spec_trans": 0.7, "clearcoat": 0.3, "sheen": 0.9,
     "specular": 0.4},
    {"clearcoat": 0.5, "clearcoat_gloss": 0.8, "main_specular_sampling_rate": 0.7,
     "clearcoat_sampling_rate": 0.5, "diffuse_reflectance_sampling_rate": 2.0,
     "spec_trans": 0.3, "metallic": 0.2},
    {"metallic": 1.0, "roughness": 0.4},
    {"spec_trans": 1.0, "eta": 1.5, "roughness": 0.05},
]

THIN = [
    {},
    {"spec_trans": 0.5, "diff_trans": 1.4, "sheen": 0.8, "anisotropic": 0.5, "eta": 1.33,
     "roughness": 0.4},
    {"spec_tint": 0.5, "sheen_tint": 0.5, "flatness": 0.3, "spec_trans": 0.3,
     "diff_trans": 0.6, "sheen": 0.4, "roughness": 0.25},
    {"spec_trans": 0.6, "diff_trans": 0.8, "eta": 1.6, "roughness": 0.3,
     "specular_reflectance_sampling_rate": 0.5, "specular_transmittance_sampling_rate": 2.0,
     "diffuse_reflectance_sampling_rate": 0.7, "diffuse_transmittance_sampling_rate": 1.5},
]


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def random_dir(rng, upper):
    while True:
        v = [rng.uniform(-1, 1) for _ in range(3)]
        if 0.05 < sum(x * x for x in v) <= 1:
            v = unit(v)
            if abs(v[2]) > 0.02:
                v[2] = abs(v[2]) if upper else -abs(v[2])
                return v


def reflect(v):
    return [-v[0], -v[1], v[2]]


def pairs(seed):
    rng = random.Random(seed)
    out = []
    for _ in range(40):
        wi = random_dir(rng, rng.random() < 0.75)
        kind = rng.random()
        if kind < 0.35:
            # Near the mirror direction (the specular lobes).
            r = reflect(wi)
            wo = unit([r[k] + rng.gauss(0, 0.15) for k in range(3)])
            if wo[2] * wi[2] <= 0:
                wo[2] = -wo[2]
        elif kind < 0.6:
            # Near straight through (transmission of thin sheets and glass).
            wo = unit([-wi[k] + rng.gauss(0, 0.25) for k in range(3)])
            if wo[2] * wi[2] >= 0:
                wo[2] = -wo[2]
        else:
            wo = random_dir(rng, rng.random() < 0.6)
        out.append((wi, wo))
    return out


def props(plugin, params):
    d = {"type": plugin,
         "base_color": {"type": "irregular",
                        "wavelengths": ", ".join(str(w) for w, _ in BASE),
                        "values": ", ".join(str(v) for _, v in BASE)}}
    d.update(params)
    return d


def evaluate(plugin, params, seed):
    bsdf = mi.load_dict(props(plugin, params))
    ctx = mi.BSDFContext()
    rows = []
    for wi, wo in pairs(seed):
        si = mi.SurfaceInteraction3f()
        si.p = [0, 0, 0]
        si.n = [0, 0, 1]
        si.sh_frame = mi.Frame3f([0, 0, 1])
        si.uv = [0.3, 0.6]
        si.wi = wi
        si.wavelengths = WAVELENGTHS
        v = bsdf.eval(ctx, si, wo)
        p = bsdf.pdf(ctx, si, wo)
        rows.append({"wi": wi, "wo": wo, "eval": [float(v[k]) for k in range(4)],
                     "pdf": float(p)})
    return rows


out = {"mitsuba_version": mi.__version__, "variant": "scalar_spectral",
       "base_color": BASE, "wavelengths": WAVELENGTHS, "cases": []}
for i, p in enumerate(PRINCIPLED):
    out["cases"].append({"plugin": "principled", "params": p,
                         "points": evaluate("principled", p, 100 + i)})
for i, p in enumerate(THIN):
    out["cases"].append({"plugin": "principledthin", "params": p,
                         "points": evaluate("principledthin", p, 200 + i)})
(HERE / "principled_points.json").write_text(json.dumps(out, indent=1) + "\n")
print("wrote", HERE / "principled_points.json",
      sum(len(c["points"]) for c in out["cases"]), "points")
