#!/usr/bin/env python3
"""Measure the Mitsuba facts listed in reference/FACTS.md and print them as JSON.

    python reference/facts.py   (a python with mitsuba + numpy, e.g. .venv from render.py)
"""
import csv
import os
import json
from pathlib import Path

import drjit as dr
import mitsuba as mi
import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
CIE_DIR = Path(os.environ.get("SPEKTRAL_CIE_DIR", "/work/shared/data/cie"))

mi.set_variant("scalar_spectral")
out = {"mitsuba_version": mi.__version__, "variant": "scalar_spectral"}


def read_csv(p):
    with open(p) as f:
        r = csv.reader(f)
        next(r)
        return np.array([[float(x) for x in row] for row in r if row])


# (a), (b) image means of the committed references
man = json.loads((HERE / "manifest.json").read_text())
for name, e in man["scenes"].items():
    out[f"{name}_mean_rgb"] = e["mean"]["image_mean_rgb"]
    out[f"{name}_mean_stderr_rgb"] = e["mean"]["image_mean_stderr_rgb"]
    out[f"{name}_hi_rgb"] = e["hi"]["image_mean_rgb"]
    out[f"{name}_hi_stderr_rgb"] = e["hi"]["image_mean_stderr_rgb"]

# (c) CIE 1931 at 5 nm nodes vs the 1 nm CSV
cie = read_csv(CIE_DIR / "cie1931_2deg_xyz_1nm.csv")
nm = np.arange(360, 831, 5)
mits = np.array([list(mi.cie1931_xyz(float(w))) for w in nm])
csvv = np.array([cie[np.argmin(np.abs(cie[:, 0] - w)), 1:4] for w in nm])
d = np.abs(mits - csvv)
i = np.unravel_index(np.argmax(d), d.shape)
out["cie_5nm_max_abs_diff_vs_csv"] = float(d.max())
out["cie_5nm_max_abs_diff_per_channel"] = d.max(axis=0).tolist()
out["cie_5nm_argmax"] = {"nm": int(nm[i[0]]), "channel": "xyz"[i[1]],
                         "mitsuba": float(mits[i]), "csv": float(csvv[i])}
# interpolation between nodes
mid = []
for w in [362.5, 401.0, 553.7, 600.5, 829.0]:
    lo = 360 + 5 * int((w - 360) // 5)
    t = (w - lo) / 5
    a, b = np.array(list(mi.cie1931_xyz(float(lo)))), np.array(list(mi.cie1931_xyz(float(lo + 5))))
    got = np.array(list(mi.cie1931_xyz(float(w))))
    lin = (1 - t) * a + t * b
    csv_at = cie[np.argmin(np.abs(cie[:, 0] - round(w))), 1:4]
    mid.append({"nm": w, "mitsuba": got.tolist(), "linear_from_5nm_nodes": lin.tolist(),
                "max_abs_dev_from_linear": float(np.abs(got - lin).max())})
out["cie_interpolation_checks"] = mid
out["cie_outside_range"] = {str(w): list(map(float, mi.cie1931_xyz(float(w)))) for w in [359.0, 355.0, 831.0, 835.0]}
# y integral over the table
ybar = mits[:, 1]
out["cie_ybar_trapezoid_integral_5nm"] = float(np.trapezoid(ybar, nm) if hasattr(np, "trapezoid") else np.trapz(ybar, nm))

# (d) D65 at 5 nm nodes
d65csv = read_csv(CIE_DIR / "illuminant_D65.csv")
spec = mi.load_dict({"type": "d65"})
si = mi.SurfaceInteraction3f()
vals = []
for w in nm:
    si.wavelengths = mi.Spectrum([float(w)] * 4)
    vals.append(float(spec.eval(si)[0]))
vals = np.array(vals)
N = 98.99741751876255
out["d65_plugin_at_560nm"] = float(vals[nm == 560][0])
out["d65_plugin_note"] = "the d65 plugin returns CIE D65 / 98.99741751876255 (so 560 nm -> 1.0101)"
have = np.isin(nm, d65csv[:, 0])
ref = np.array([d65csv[d65csv[:, 0] == w, 1][0] for w in nm[have]])
out["d65_csv_range_nm"] = [float(d65csv[0, 0]), float(d65csv[-1, 0])]
out["d65_max_abs_diff_plugin_times_N_vs_csv_360_780"] = float(np.abs(vals[have] * N - ref).max())
out["d65_max_rel_diff_plugin_times_N_vs_csv_360_780"] = float((np.abs(vals[have] * N - ref) / ref).max())
out["d65_plugin_times_N_beyond_csv"] = {str(int(w)): float(v * N) for w, v in zip(nm[~have], vals[~have])}
# between nodes
for w in [562.5, 401.0]:
    lo = 360 + 5 * int((w - 360) // 5)
    t = (w - lo) / 5
    si.wavelengths = mi.Spectrum([float(w)] * 4)
    got = float(spec.eval(si)[0])
    lin = (1 - t) * vals[nm == lo][0] + t * vals[nm == lo + 5][0]
    out[f"d65_at_{w}_dev_from_linear"] = got - lin

# (e) a rectangle light seen directly by the sensor: camera facing the emitting side of a
# rectangle that fills the whole view, max_depth 1 (emission only)
def direct(radiance):
    sc = mi.load_dict({
        "type": "scene",
        "integrator": {"type": "path", "max_depth": 1},
        "sensor": {"type": "perspective", "fov": 30,
                   "to_world": mi.ScalarTransform4f().look_at(origin=[0, 0, 2], target=[0, 0, 0], up=[0, 1, 0]),
                   "film": {"type": "hdrfilm", "width": 16, "height": 16, "component_format": "float32",
                            "rfilter": {"type": "gaussian"}},
                   "sampler": {"type": "independent"}},
        "light": {"type": "rectangle", "emitter": {"type": "area", "radiance": radiance}},
    })
    imgs = [np.array(mi.render(sc, seed=s, spp=1024), dtype=np.float64).mean(axis=(0, 1)) for s in range(8)]
    imgs = np.array(imgs)
    return imgs.mean(0).tolist(), (imgs.std(0, ddof=1) / np.sqrt(len(imgs))).tolist()

out["light_direct_rgb_17_12_4"], out["light_direct_rgb_17_12_4_stderr"] = direct({"type": "rgb", "value": [17, 12, 4]})
out["light_direct_rgb_1_1_1"], out["light_direct_rgb_1_1_1_stderr"] = direct({"type": "rgb", "value": [1, 1, 1]})
out["light_direct_uniform_1"], out["light_direct_uniform_1_stderr"] = direct({"type": "uniform", "value": 1.0})
# back side of the rectangle: emitters are one-sided
sc_back = mi.load_dict({
    "type": "scene", "integrator": {"type": "path", "max_depth": 1},
    "sensor": {"type": "perspective", "fov": 30,
               "to_world": mi.ScalarTransform4f().look_at(origin=[0, 0, -2], target=[0, 0, 0], up=[0, 1, 0]),
               "film": {"type": "hdrfilm", "width": 16, "height": 16, "component_format": "float32"}},
    "light": {"type": "rectangle", "emitter": {"type": "area", "radiance": {"type": "rgb", "value": [17, 12, 4]}}},
})
out["light_back_side_rgb"] = np.array(mi.render(sc_back, spp=64), dtype=np.float64).mean(axis=(0, 1)).tolist()
# the same through the spectral pipeline with a uniform grey check
print(json.dumps(out, indent=1))
