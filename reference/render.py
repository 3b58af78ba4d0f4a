#!/usr/bin/env python3
"""Regenerate spektral's Mitsuba 3 reference images.

Usage (from anywhere, on a clean machine with python3 >= 3.9):

    python3 reference/render.py                     # render every scene in SCENES
    python3 reference/render.py --scene cornell-box # only one scene (manifest is merged)
    python3 reference/render.py --check cornell-box --spp 16 [--k 8] [--out DIR]

Interpreter: unless SPEKTRAL_REF_PYTHON_OK=1 is set, the script creates `.venv` in the
repository root (if missing), pip-installs the pinned mitsuba + numpy into it, and re-executes
itself with that interpreter. With SPEKTRAL_REF_PYTHON_OK=1 it uses whatever python runs it
(that python must already have `mitsuba` and `numpy`).

What it writes, for each scene NAME (scenes/NAME.xml), under reference/NAME/:
  mean.exr    float32 RGB, mean of K independent renders (seeds MEAN_SEED0 .. +K-1) at `spp`
  var.exr     float32 RGB, per-pixel variance OF THE MEAN: sample variance (ddof=1) of the
              K renders divided by K
  hi.exr      float32 RGB, mean of HI_K renders (seeds HI_SEED0 .. +HI_K-1) at `hi_spp` each,
              i.e. a HI_K*hi_spp spp image
  hi_var.exr  its variance of the mean, computed the same way
and reference/manifest.json (versions, variant, spp, K, seeds, SHA-256 of the scene files
and of every output, per-sub-render image means, and for the Cornell box
`relmse_64spp_vs_hi`).

The mean and hi seed ranges are disjoint on purpose: Mitsuba's independent sampler with the
same seed and a larger spp re-uses the same random numbers for the first samples, so
renders with equal seeds are strongly correlated (correlation ~0.84 between 4 and 8 spp).

--check renders a quick low-spp version (K=8 by default, seeds CHECK_SEED0..) into
target/reference-check/NAME/ (or --out DIR), and compares it with the committed reference
using the procedure of design.md section 5 (per-value Student-t test with Welch dof and Sidak alpha, image-mean
test within 4 standard errors). Exit status 1 if a test fails.
"""

import hashlib
import json
import os
import platform
import subprocess
import sys
import time
import venv
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
SCENE_DIR = REPO / "scenes"
VENV = REPO / ".venv"

MITSUBA_PIN = "mitsuba==3.9.1"
NUMPY_PIN = "numpy"
VARIANT = "scalar_spectral"

# name: spp per sub-render, K sub-renders, hi spp per sub-render, hi K
SCENES = {
    "cornell-box": dict(spp=64, k=32, hi_spp=128, hi_k=32),
    "furnace-sphere": dict(spp=16, k=32, hi_spp=128, hi_k=32),
}

MEAN_SEED0 = 0
HI_SEED0 = 1000
CHECK_SEED0 = 100000

# relMSE of a single 64-spp render (the seed-MEAN_SEED0 sub-render of mean.exr) vs hi.exr
RELMSE_SCENE = "cornell-box"
RELMSE_SPP = 64


# --------------------------------------------------------------------------------------
# interpreter bootstrap
# --------------------------------------------------------------------------------------
def venv_python():
    if os.name == "nt":
        return VENV / "Scripts" / "python.exe"
    return VENV / "bin" / "python"


def bootstrap():
    if os.environ.get("SPEKTRAL_REF_PYTHON_OK") == "1":
        return
    py = venv_python()
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    if not py.exists():
        print(f"[render.py] creating {VENV}", file=sys.stderr)
        venv.create(VENV, with_pip=True)
    probe = subprocess.run([str(py), "-c", "import mitsuba, numpy"], capture_output=True)
    if probe.returncode != 0:
        print(f"[render.py] installing {MITSUBA_PIN} {NUMPY_PIN} into {VENV}", file=sys.stderr)
        subprocess.check_call([str(py), "-m", "pip", "install", "--upgrade", "pip"])
        subprocess.check_call([str(py), "-m", "pip", "install", MITSUBA_PIN, NUMPY_PIN])
    os.execv(str(py), [str(py), str(Path(__file__).resolve())] + sys.argv[1:])


# --------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------
def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def write_exr(mi, np, path, arr):
    arr = np.ascontiguousarray(arr, dtype=np.float32)
    bmp = mi.Bitmap(arr, mi.Bitmap.PixelFormat.RGB)
    bmp.write(str(path))


def read_exr(mi, np, path):
    return np.array(mi.Bitmap(str(path)), dtype=np.float64)


def render_stack(mi, np, scene_path, spp, seeds, label):
    """Render one sub-image per seed; return (stack [K,H,W,3] float64, seconds of rendering)."""
    scene = mi.load_file(str(scene_path), spp=spp)
    imgs = []
    t_render = 0.0
    for i, s in enumerate(seeds):
        t0 = time.perf_counter()
        img = mi.render(scene, seed=int(s), spp=spp)
        a = np.array(img, dtype=np.float64)
        t_render += time.perf_counter() - t0
        if a.ndim != 3 or a.shape[2] != 3:
            raise SystemExit(f"{scene_path}: expected an RGB film, got shape {a.shape}")
        imgs.append(a)
        print(f"  {label}: seed {s} ({i + 1}/{len(seeds)}) {t_render:.1f}s", file=sys.stderr, end="\r")
    print(file=sys.stderr)
    return np.stack(imgs), t_render


def mean_and_var_of_mean(np, stack):
    k = stack.shape[0]
    mean = stack.mean(axis=0)
    var = stack.var(axis=0, ddof=1) / k
    return mean, var


def relmse(np, a, b):
    return float(np.mean((a - b) ** 2 / (b ** 2 + 0.01)))


def image_means(np, stack):
    return stack.mean(axis=(1, 2))  # [K,3]


def load_manifest():
    p = HERE / "manifest.json"
    if p.exists():
        return json.loads(p.read_text())
    return {}


# --------------------------------------------------------------------------------------
# reference mode
# --------------------------------------------------------------------------------------
def render_reference(mi, np, names):
    manifest = load_manifest()
    manifest.update(
        {
            "generator": "reference/render.py",
            "mitsuba_version": mi.__version__,
            "variant": VARIANT,
            "numpy_version": np.__version__,
            "python_version": platform.python_version(),
            "platform": platform.platform(),
            "variance_definition": "var.exr = sample variance (ddof=1) across K sub-renders / K "
            "(variance of the mean image)",
            "relmse_definition": "mean((a-b)^2/(b^2+0.01)) over all pixels and channels",
        }
    )
    scenes = manifest.setdefault("scenes", {})
    for name in names:
        cfg = SCENES[name]
        scene_path = SCENE_DIR / f"{name}.xml"
        out = HERE / name
        out.mkdir(parents=True, exist_ok=True)
        print(f"[render.py] {name}", file=sys.stderr)

        seeds = list(range(MEAN_SEED0, MEAN_SEED0 + cfg["k"]))
        stack, t_mean = render_stack(mi, np, scene_path, cfg["spp"], seeds, "mean")
        mean, var = mean_and_var_of_mean(np, stack)
        means_k = image_means(np, stack)
        first = stack[0]
        del stack

        hi_seeds = list(range(HI_SEED0, HI_SEED0 + cfg["hi_k"]))
        hstack, t_hi = render_stack(mi, np, scene_path, cfg["hi_spp"], hi_seeds, "hi")
        hi, hi_var = mean_and_var_of_mean(np, hstack)
        hi_means_k = image_means(np, hstack)
        del hstack

        files = {}
        for fname, arr in [("mean.exr", mean), ("var.exr", var), ("hi.exr", hi), ("hi_var.exr", hi_var)]:
            write_exr(mi, np, out / fname, arr)
            files[fname] = sha256(out / fname)

        h, w, _ = mean.shape
        entry = {
            "scene_file": f"scenes/{name}.xml",
            "scene_sha256": sha256(scene_path),
            "width": w,
            "height": h,
            "mean": {
                "spp_per_subrender": cfg["spp"],
                "k": cfg["k"],
                "seeds": seeds,
                "total_spp": cfg["spp"] * cfg["k"],
                "render_seconds": round(t_mean, 2),
                "image_mean_rgb": mean.mean(axis=(0, 1)).tolist(),
                "image_mean_stderr_rgb": (means_k.std(axis=0, ddof=1) / np.sqrt(cfg["k"])).tolist(),
                "subrender_image_means_rgb": means_k.tolist(),
            },
            "hi": {
                "spp_per_subrender": cfg["hi_spp"],
                "k": cfg["hi_k"],
                "seeds": hi_seeds,
                "total_spp": cfg["hi_spp"] * cfg["hi_k"],
                "render_seconds": round(t_hi, 2),
                "image_mean_rgb": hi.mean(axis=(0, 1)).tolist(),
                "image_mean_stderr_rgb": (hi_means_k.std(axis=0, ddof=1) / np.sqrt(cfg["hi_k"])).tolist(),
                "subrender_image_means_rgb": hi_means_k.tolist(),
            },
            "files": {f"reference/{name}/{k}": v for k, v in files.items()},
        }
        if name == RELMSE_SCENE and cfg["spp"] == RELMSE_SPP:
            entry["relmse_64spp_vs_hi"] = relmse(np, first, hi)
            entry["relmse_64spp_vs_hi_note"] = (
                f"single {RELMSE_SPP}-spp render (seed {MEAN_SEED0}) vs hi.exr "
                f"({cfg['hi_spp'] * cfg['hi_k']} spp, disjoint seeds)"
            )
            entry["relmse_mean_vs_hi"] = relmse(np, mean, hi)
        scenes[name] = entry
        print(f"  image mean {entry['mean']['image_mean_rgb']}  hi {entry['hi']['image_mean_rgb']}", file=sys.stderr)

    (HERE / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    print(f"[render.py] wrote {HERE / 'manifest.json'}", file=sys.stderr)


# --------------------------------------------------------------------------------------
# check mode
# --------------------------------------------------------------------------------------
def betainc_reg(np, a, b, x, iters=300):
    """Regularised incomplete beta I_x(a, b), vectorised over x (and a), Lentz continued fraction."""
    from math import lgamma

    x = np.asarray(x, dtype=np.float64)
    a = np.broadcast_to(np.asarray(a, dtype=np.float64), x.shape)
    lg = np.vectorize(lgamma)
    swap = x > (a + 1.0) / (a + b + 2.0)
    aa = np.where(swap, b, a)
    bb = np.where(swap, a, b)
    xx = np.where(swap, 1.0 - x, x)
    xx = np.clip(xx, 1e-300, 1.0)
    lbeta = lg(aa) + lg(bb) - lg(aa + bb)
    front = np.exp(aa * np.log(xx) + bb * np.log1p(-np.minimum(xx, 1 - 1e-16)) - lbeta) / aa
    tiny = 1e-300
    c = np.ones_like(xx)
    d = 1.0 - (aa + bb) * xx / (aa + 1.0)
    d = np.where(np.abs(d) < tiny, tiny, d)
    d = 1.0 / d
    f = d.copy()
    for m in range(1, iters):
        for even in (True, False):
            if even:
                num = m * (bb - m) * xx / ((aa + 2 * m - 1) * (aa + 2 * m))
            else:
                num = -(aa + m) * (aa + bb + m) * xx / ((aa + 2 * m) * (aa + 2 * m + 1))
            d = 1.0 + num * d
            d = np.where(np.abs(d) < tiny, tiny, d)
            c = 1.0 + num / c
            c = np.where(np.abs(c) < tiny, tiny, c)
            d = 1.0 / d
            f = f * c * d
        if np.all(np.abs(c * d - 1.0) < 1e-12):
            break
    r = front * f
    return np.where(swap, 1.0 - r, r)


def student_t_sf2(np, t, dof):
    """Two-sided Student-t p-value P(|T| >= |t|) with (per-value) degrees of freedom dof."""
    t = np.asarray(t, dtype=np.float64)
    dof = np.broadcast_to(np.asarray(dof, dtype=np.float64), t.shape)
    x = dof / (dof + t * t)
    return betainc_reg(np, dof / 2.0, 0.5, x)


def check(mi, np, name, spp, k, out_dir, seed0, bias_scale=1.0):
    if name not in SCENES:
        raise SystemExit(f"unknown scene {name!r}; known: {', '.join(SCENES)}")
    scene_path = SCENE_DIR / f"{name}.xml"
    out = Path(out_dir) if out_dir else REPO / "target" / "reference-check" / name
    out.mkdir(parents=True, exist_ok=True)
    seeds = list(range(seed0, seed0 + k))
    stack, t = render_stack(mi, np, scene_path, spp, seeds, "check")
    if bias_scale != 1.0:
        stack = stack * bias_scale  # test of the test: a deliberately biased render must fail
    mean, var = mean_and_var_of_mean(np, stack)
    means_k = image_means(np, stack)
    write_exr(mi, np, out / "mean.exr", mean)
    write_exr(mi, np, out / "var.exr", var)
    result = {
        "scene": name,
        "mitsuba_version": mi.__version__,
        "variant": VARIANT,
        "spp_per_subrender": spp,
        "k": k,
        "seeds": seeds,
        "render_seconds": round(t, 2),
        "bias_scale": bias_scale,
        "scene_sha256": sha256(scene_path),
        "image_mean_rgb": mean.mean(axis=(0, 1)).tolist(),
        "image_mean_stderr_rgb": (means_k.std(axis=0, ddof=1) / np.sqrt(k)).tolist(),
        "subrender_image_means_rgb": means_k.tolist(),
    }
    ok = True
    ref_dir = HERE / name
    man = load_manifest().get("scenes", {}).get(name)
    if (ref_dir / "mean.exr").exists() and man:
        if man["scene_sha256"] != result["scene_sha256"]:
            print(f"WARNING: scenes/{name}.xml changed since the reference was rendered", file=sys.stderr)
            result["scene_changed"] = True
        for which, mfile, vfile in [("mean", "mean.exr", "var.exr"), ("hi", "hi.exr", "hi_var.exr")]:
            ref = read_exr(mi, np, ref_dir / mfile)
            rvar = read_exr(mi, np, ref_dir / vfile)
            denom = np.sqrt(np.maximum(var + rvar, 1e-20))
            z = (mean - ref) / denom
            n = z.size
            alpha = 1.0 - 0.99 ** (1.0 / n)
            # Welch-Satterthwaite degrees of freedom for the sum of two variance estimates
            kr = man[which]["k"]
            vv = np.maximum(var, 1e-30) ** 2 / (k - 1) + np.maximum(rvar, 1e-30) ** 2 / (kr - 1)
            dof = np.clip((var + rvar) ** 2 / np.maximum(vv, 1e-300), 1.0, 1e6)
            p = student_t_sf2(np, z, dof)
            frac = float(np.mean(p <= alpha))
            ref_means = np.array(man[which]["image_mean_rgb"])
            ref_se = np.array(man[which]["image_mean_stderr_rgb"])
            se = np.sqrt(np.array(result["image_mean_stderr_rgb"]) ** 2 + ref_se ** 2)
            dmean = mean.mean(axis=(0, 1)) - ref_means
            # 4 SE for K large; with a small K the SE itself is uncertain, so use the same
            # two-sided level (p = 6.3e-5) on a Student t with Welch-Satterthwaite dof
            s2c = np.array(result["image_mean_stderr_rgb"]) ** 2
            s2r = ref_se ** 2
            mdof = (s2c + s2r) ** 2 / np.maximum(s2c ** 2 / (k - 1) + s2r ** 2 / (kr - 1), 1e-300)
            mp = student_t_sf2(np, dmean / se, mdof)
            mean_ok = bool(np.all(mp > 6.334e-5))
            value_ok = frac <= 0.0025
            ok = ok and mean_ok and value_ok
            result[f"vs_{which}"] = {
                "note": "per-value t test, Welch-Satterthwaite dof, Sidak alpha over 3*W*H values",
                "sidak_alpha": alpha,
                "fraction_p_le_alpha": frac,
                "per_value_pass": value_ok,
                "image_mean_diff_rgb": dmean.tolist(),
                "image_mean_diff_in_se": (dmean / se).tolist(),
                "image_mean_welch_dof": mdof.tolist(),
                "image_mean_p_two_sided": mp.tolist(),
                "image_mean_pass": mean_ok,
                "relmse": relmse(np, mean, ref),
            }
    else:
        result["note"] = "no committed reference found; nothing compared"
    result["pass"] = ok
    (out / "check.json").write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result, indent=1))
    return ok


# --------------------------------------------------------------------------------------
def main():
    import argparse

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", action="append", help="render only this scene (repeatable)")
    ap.add_argument("--check", metavar="SCENE", help="quick low-spp cross-check of SCENE")
    ap.add_argument("--spp", type=int, default=16, help="spp per sub-render for --check")
    ap.add_argument("--k", type=int, default=8, help="number of sub-renders for --check")
    ap.add_argument("--out", help="output folder for --check (default target/reference-check/SCENE)")
    ap.add_argument("--bias-scale", type=float, default=1.0,
                    help="multiply the --check render by this factor (test of the test, e.g. 1.02)")
    ap.add_argument("--seed0", type=int, default=CHECK_SEED0, help="first seed for --check")
    args = ap.parse_args()

    bootstrap()
    import mitsuba as mi
    import numpy as np

    mi.set_variant(VARIANT)
    if args.check:
        sys.exit(0 if check(mi, np, args.check, args.spp, args.k, args.out, args.seed0, args.bias_scale) else 1)
    names = args.scene or list(SCENES)
    for n in names:
        if n not in SCENES:
            raise SystemExit(f"unknown scene {n!r}; known: {', '.join(SCENES)}")
    render_reference(mi, np, names)


if __name__ == "__main__":
    main()
