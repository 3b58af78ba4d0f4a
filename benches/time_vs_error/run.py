#!/usr/bin/env python3
"""Time-versus-error benchmark: spektral against Mitsuba 3.9.1 (scalar_spectral, llvm_ad_spectral).

    python3 benches/time_vs_error/run.py                     # full run, default scenes
    python3 benches/time_vs_error/run.py --quick             # smoke test: 1 scene, spp 4,16,64
    python3 benches/time_vs_error/run.py --scenes cornell-box,point-light --spp 4,16,64,256

For every scene it renders an image with each renderer at each spp, measures the time and the
relMSE = mean((a-b)^2/(b^2+0.01)) against the committed Mitsuba reference, and writes
results.json, results.md and plot_NAME.svg next to this script (see README.md here).

Interpreter: unless SPEKTRAL_BENCH_PYTHON_OK=1 is set, the script creates `.venv` in the
repository root if missing, pip-installs mitsuba==3.9.1 + numpy into it when they do not import,
and re-executes itself with that interpreter (the same venv reference/render.py uses).
It runs `cargo build --release` first unless --no-build is given.
"""

import argparse
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import venv
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
VENV = REPO / ".venv"
BIN = REPO / "target" / "release" / "spektral"
MANIFEST = REPO / "reference" / "manifest.json"

MITSUBA_PIN = "mitsuba==3.9.1"
NUMPY_PIN = "numpy"

DEFAULT_SCENES = ["cornell-box", "dielectric-sphere", "conductor-presets", "constant-env", "point-light"]
DEFAULT_SPPS = [4, 8, 16, 32, 64, 128, 256]
QUICK_SCENE = "cornell-box"
QUICK_SPPS = [4, 16, 64]
RENDERERS = ["spektral", "scalar_spectral", "llvm_ad_spectral"]
MITSUBA_VARIANTS = ["scalar_spectral", "llvm_ad_spectral"]

# Seeds. The references use 0..31 (mean.exr) and 1000..1031 (hi.exr); Mitsuba renders with equal
# seeds share random numbers, so every seed here is >= 5000. The error image of spp index i uses
# SEED_ERROR + i; extra timing repeats use SEED_REPEAT + 100*r + i; llvm warm-ups SEED_WARMUP + i.
SEED_ERROR = 5000
SEED_WARMUP = 6000
SEED_REPEAT = 7000

# Level at which times are compared: the relMSE Mitsuba llvm_ad_spectral reaches at this spp.
TARGET_SPP = 64
EPS = 0.01  # the relMSE denominator offset


# ------------------------------------------------------------------------------------------------
# environment
# ------------------------------------------------------------------------------------------------
def venv_python():
    return VENV / ("Scripts/python.exe" if os.name == "nt" else "bin/python")


def bootstrap(script=None):
    """Re-executes `script` (default: this file) with the project's venv interpreter."""
    script = Path(script or __file__).resolve()
    if os.environ.get("SPEKTRAL_BENCH_PYTHON_OK") == "1":
        return
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    py = venv_python()
    if not py.exists():
        print(f"[time_vs_error] creating {VENV}", file=sys.stderr)
        venv.create(VENV, with_pip=True)
    if subprocess.run([str(py), "-c", "import mitsuba, numpy"], capture_output=True).returncode != 0:
        print(f"[time_vs_error] installing {MITSUBA_PIN} {NUMPY_PIN} into {VENV}", file=sys.stderr)
        subprocess.check_call([str(py), "-m", "pip", "install", "--upgrade", "pip"])
        subprocess.check_call([str(py), "-m", "pip", "install", MITSUBA_PIN, NUMPY_PIN])
    os.execv(str(py), [str(py), str(script)] + sys.argv[1:])


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def loadavg():
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return None


def git_rev():
    try:
        r = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True, text=True)
        d = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True)
        if r.returncode == 0:
            return r.stdout.strip() + ("-dirty" if d.stdout.strip() else "")
    except OSError:
        pass
    return None


def log(msg):
    print(f"[time_vs_error] {msg}", file=sys.stderr, flush=True)


# ------------------------------------------------------------------------------------------------
# Mitsuba child process: one variant, one scene, all spp values
# ------------------------------------------------------------------------------------------------
def child_main(a):
    out = Path(a.out)
    info = {"variant": a.child, "ok": False}
    try:
        import drjit as dr
        import mitsuba as mi
        import numpy as np

        mi.set_variant(a.child)
    except Exception as e:  # variant does not load (e.g. no libLLVM)
        info["error"] = f"{type(e).__name__}: {e}"
        (out / f"{a.child}.json").write_text(json.dumps(info))
        return 0
    is_jit = a.child.startswith(("llvm", "cuda"))

    def timed_render(scene, seed, spp):
        t0 = time.perf_counter()
        img = mi.render(scene, seed=seed, spp=spp)
        arr = np.array(img, dtype=np.float32)
        if is_jit:
            dr.sync_thread()
        return time.perf_counter() - t0, arr

    t0 = time.perf_counter()
    scene = mi.load_file(a.scene_file, **dict(d.split("=", 1) for d in a.define))
    info["load_seconds"] = round(time.perf_counter() - t0, 4)
    runs = []
    for i, spp in enumerate(a.spps):
        rec = {"spp": spp, "seed": SEED_ERROR + i, "loadavg_before": loadavg()}
        if is_jit:
            # Warm-up at the same spp with another seed: traces + compiles the kernels, so the
            # timed render below measures execution only.
            rec["warmup_seconds"] = round(timed_render(scene, SEED_WARMUP + i, spp)[0], 4)
        c0 = time.process_time()
        dt, arr = timed_render(scene, SEED_ERROR + i, spp)
        rec["cpu_seconds_first"] = round(time.process_time() - c0, 4)
        np.save(out / f"{a.child}_{spp}_0.npy", arr)
        times = [dt]
        r = 1
        while r < a.max_repeats and (r < a.min_images or sum(times) < a.min_time):
            dt, arr = timed_render(scene, SEED_REPEAT + 100 * r + i, spp)
            np.save(out / f"{a.child}_{spp}_{r}.npy", arr)
            times.append(dt)
            r += 1
        rec["times"] = [round(t, 5) for t in times]
        rec["seconds"] = round(statistics.median(times), 5)
        rec["loadavg_after"] = loadavg()
        runs.append(rec)
        log(f"  {a.child} {spp:>4} spp: {rec['seconds']:.4f} s (median of {len(times)})"
            + (f", warm-up {rec['warmup_seconds']:.2f} s" if is_jit else ""))
    info.update(ok=True, runs=runs, mitsuba_version=mi.__version__)
    (out / f"{a.child}.json").write_text(json.dumps(info))
    return 0


def run_mitsuba(variant, scene_file, spps, work, args):
    cmd = [sys.executable, str(Path(__file__).resolve()), "--child", variant, "--scene-file", str(scene_file),
           "--spp", ",".join(map(str, spps)), "--out", str(work),
           "--min-time", str(args.min_time), "--max-repeats", str(args.max_repeats),
           "--min-images", str(args.min_images)] + [f"--define={d}" for d in args.define]
    env = dict(os.environ, SPEKTRAL_BENCH_PYTHON_OK="1")
    p = subprocess.run(cmd, env=env)
    res_path = Path(work) / f"{variant}.json"
    if not res_path.exists():
        return {"variant": variant, "ok": False, "error": f"child exited with status {p.returncode}"}
    return json.loads(res_path.read_text())


# ------------------------------------------------------------------------------------------------
# spektral
# ------------------------------------------------------------------------------------------------
SUMMARY_RE = re.compile(r"rendered (\d+)\D+(\d+) at (\d+) spp in ([0-9.]+) s \(([0-9.]+) M samples/s\)")


def spektral_once(scene_file, spp, seed, out_exr, defines=()):
    cmd = [str(BIN), "render", str(scene_file), "--spp", str(spp), "--seed", str(seed), "--batches", "1",
           "-o", str(out_exr)] + [f"-D{d}" for d in defines]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"spektral failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr}")
    m = None
    for line in p.stderr.splitlines():
        m = SUMMARY_RE.search(line) or m
    if m is None:
        raise RuntimeError(f"no summary line in spektral's stderr:\n{p.stderr}")
    w, h, _, secs, msps = int(m.group(1)), int(m.group(2)), int(m.group(3)), float(m.group(4)), float(m.group(5))
    # The summary prints seconds with 2 decimals; for short renders the throughput (3 significant
    # digits when >= 1 M samples/s) gives the render time more precisely, if they agree.
    render = secs
    if msps > 0:
        derived = w * h * spp / (msps * 1e6)
        if abs(derived - secs) <= 0.0051 + 0.01 * secs:
            render = derived
    return {"render_seconds": render, "reported_seconds": secs, "msamples_per_s": msps, "process_seconds": wall}


def run_spektral(scene_file, spps, work, args):
    runs = []
    for i, spp in enumerate(spps):
        rec = {"spp": spp, "seed": SEED_ERROR + i, "loadavg_before": loadavg()}
        c0 = os.times()
        first = spektral_once(scene_file, spp, SEED_ERROR + i, Path(work) / f"spektral_{spp}_0.exr", args.define)
        c1 = os.times()
        rec["cpu_seconds_first"] = round((c1.children_user - c0.children_user) + (c1.children_system - c0.children_system), 4)
        reps = [first]
        r = 1
        while r < args.max_repeats and (r < args.min_images or sum(x["render_seconds"] for x in reps) < args.min_time):
            reps.append(spektral_once(scene_file, spp, SEED_REPEAT + 100 * r + i, Path(work) / f"spektral_{spp}_{r}.exr",
                                     args.define))
            r += 1
        rec["times"] = [round(x["render_seconds"], 5) for x in reps]
        rec["process_times"] = [round(x["process_seconds"], 5) for x in reps]
        rec["seconds"] = round(statistics.median(rec["times"]), 5)
        rec["process_seconds"] = round(statistics.median(rec["process_times"]), 5)
        rec["reported_seconds_first"] = first["reported_seconds"]
        rec["msamples_per_s_first"] = first["msamples_per_s"]
        rec["loadavg_after"] = loadavg()
        runs.append(rec)
        log(f"  spektral {spp:>4} spp: {rec['seconds']:.4f} s render, {rec['process_seconds']:.4f} s process "
            f"(median of {len(reps)})")
    return {"variant": "spektral", "ok": True, "runs": runs}


# ------------------------------------------------------------------------------------------------
# error and analysis
# ------------------------------------------------------------------------------------------------
def read_exr(mi, np, path):
    bmp = mi.Bitmap(str(path))
    names = [bmp.struct_()[j].name for j in range(bmp.channel_count())]
    arr = np.array(bmp, dtype=np.float64)
    if arr.ndim == 2:
        arr = arr[..., None]
    return arr, names


def relmse(np, a, b):
    return float(np.mean((a - b) ** 2 / (b * b + EPS)))


def reference_paths(name, entry):
    d = REPO / "reference" / name
    if "hi" in entry and (d / "hi.exr").exists():
        return d / "hi.exr", d / "hi_var.exr", entry["hi"].get("total_spp")
    return d / "mean.exr", d / "var.exr", entry["mean"].get("total_spp")


def _log_pts(runs, key):
    pts = [(r["seconds"], r[key]) for r in runs if r.get(key) is not None and r[key] > 0 and r["seconds"] > 0]
    return sorted(pts)


def power_fit(pts):
    """Least squares log e = a - b log t. Returns (a, b) or None."""
    if len(pts) < 2:
        return None
    xs = [math.log(t) for t, _ in pts]
    ys = [math.log(e) for _, e in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx <= 0:
        return None
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return my - slope * mx, -slope


def time_at_interp(pts, target):
    """Time where the log-log polyline (points ordered by time) first reaches `target`."""
    lt = math.log(target)
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        l0, l1 = math.log(e0), math.log(e1)
        if (l0 - lt) * (l1 - lt) <= 0 and l0 != l1:
            f = (lt - l0) / (l1 - l0)
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    for t, e in pts:
        if e == target:
            return t
    return None


def time_at_fit(fit, target):
    if fit is None or fit[1] <= 0:
        return None
    a, b = fit
    return math.exp((a - math.log(target)) / b)


def analyse_scene(sc):
    """Fits, target level and time ratios for one scene (mutates sc)."""
    rends = sc["renderers"]
    fits = {}
    for name, rr in rends.items():
        if not rr.get("ok"):
            continue
        # Fit only points that are not dominated by the reference's own noise (corrected > floor).
        reliable = [r for r in rr["runs"] if r.get("relmse_corrected") and r["relmse_corrected"] > sc["floor"]]
        fit = power_fit(_log_pts(reliable, "relmse_corrected"))
        fits[name] = fit
        rr["fit"] = None if fit is None else {"a": fit[0], "b": fit[1], "points": len(reliable),
                                              "form": "ln relMSE_corrected = a - b ln seconds"}
    base = next((v for v in ("llvm_ad_spectral", "scalar_spectral") if rends.get(v, {}).get("ok")), None)
    target = None
    if base is not None:
        runs = rends[base]["runs"]
        spps = [r["spp"] for r in runs]
        tspp = TARGET_SPP if TARGET_SPP in spps else spps[len(spps) // 2]
        r = next(r for r in runs if r["spp"] == tspp)
        if r.get("relmse_corrected") and r["relmse_corrected"] > 0:
            target = {"relmse_corrected": r["relmse_corrected"], "renderer": base, "spp": tspp}
        elif r["relmse_raw"] > 0:
            target = {"relmse_corrected": None, "relmse_raw": r["relmse_raw"], "renderer": base, "spp": tspp}
    sc["target"] = target
    sc["time_at_target"] = {}
    sc["ratios"] = {}
    if target is None:
        return
    key = "relmse_corrected" if target.get("relmse_corrected") else "relmse_raw"
    lvl = target[key]
    target["measure"] = key
    for name, rr in rends.items():
        if not rr.get("ok"):
            continue
        pts = _log_pts(rr["runs"], key)
        ti = time_at_interp(pts, lvl)
        tf = time_at_fit(fits.get(name) if key == "relmse_corrected" else power_fit(pts), lvl)
        sc["time_at_target"][name] = {"interp": ti, "fit": tf}
    tt = sc["time_at_target"]
    if "spektral" not in tt:
        return
    for other in MITSUBA_VARIANTS:
        if other not in tt:
            continue
        ent = {}
        for how in ("interp", "fit"):
            a, b = tt["spektral"][how], tt[other][how]
            ent[how] = (a / b) if (a and b) else None
        ent["value"] = ent["interp"] if ent["interp"] is not None else ent["fit"]
        ent["method"] = "interp" if ent["interp"] is not None else ("fit" if ent["fit"] is not None else None)
        sc["ratios"][f"spektral/{other}"] = ent


# ------------------------------------------------------------------------------------------------
# output: SVG, Markdown
# ------------------------------------------------------------------------------------------------
COLORS = {"spektral": "#d62728", "scalar_spectral": "#1f77b4", "llvm_ad_spectral": "#2ca02c"}


def _fmt_num(v):
    if v == 0:
        return "0"
    e = math.floor(math.log10(abs(v)) + 1e-9)
    m = v / 10 ** e
    if -2 <= e <= 3:
        s = f"{v:.{max(0, -e)}f}"
        return s
    return f"{m:g}e{e}" if abs(m - 1) > 1e-9 else f"1e{e}"


def log_ticks(lo, hi):
    """Major ticks (value, label) and minor tick values for a log axis over [lo, hi]."""
    e0, e1 = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    major, minor = [], []
    span = math.log10(hi) - math.log10(lo)
    mults = [1] if span > 2.5 else ([1, 2, 5] if span > 0.8 else [1, 2, 3, 5])
    for e in range(e0, e1 + 1):
        for m in range(1, 10):
            v = m * 10.0 ** e
            if lo * (1 - 1e-9) <= v <= hi * (1 + 1e-9):
                (major if m in mults else minor).append(v)
    return [(v, _fmt_num(v)) for v in major], minor


def _esc(s):
    return str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def svg_plot(sc, path):
    W, H = 720, 480
    L, R, T, B = 80, 200, 50, 60
    pw, ph = W - L - R, H - T - B
    series = []
    for name in RENDERERS:
        rr = sc["renderers"].get(name)
        if not rr or not rr.get("ok"):
            continue
        pts_c = [(r["seconds"], r["relmse_corrected"], r["spp"]) for r in rr["runs"]
                 if r.get("relmse_corrected") and r["relmse_corrected"] > 0 and r["seconds"] > 0]
        pts_r = [(r["seconds"], r["relmse_raw"], r["spp"]) for r in rr["runs"] if r["relmse_raw"] > 0 and r["seconds"] > 0]
        series.append((name, sorted(pts_c), sorted(pts_r)))
    allp = [p for _, c, r in series for p in c + r]
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" '
           f'font-family="DejaVu Sans, Helvetica, Arial, sans-serif" font-size="12">',
           f'<rect x="0" y="0" width="{W}" height="{H}" fill="white"/>',
           f'<text x="{L + pw / 2}" y="22" text-anchor="middle" font-size="15" font-weight="bold">'
           f'{_esc(sc["name"])}: relMSE vs render time</text>']
    if not allp:
        out.append(f'<text x="{W / 2}" y="{H / 2}" text-anchor="middle">no data</text></svg>')
        Path(path).write_text("\n".join(out))
        return
    xs = [p[0] for p in allp]
    ys = [p[1] for p in allp] + ([sc["floor"]] if sc["floor"] > 0 else [])
    x_lo, x_hi = min(xs) / 1.3, max(xs) * 1.3
    y_lo, y_hi = min(ys) / 1.5, max(ys) * 1.5
    lx0, lx1, ly0, ly1 = map(math.log10, (x_lo, x_hi, y_lo, y_hi))

    def X(v):
        return L + (math.log10(v) - lx0) / (lx1 - lx0) * pw

    def Y(v):
        return T + ph - (math.log10(v) - ly0) / (ly1 - ly0) * ph

    sub = f'{sc["width"]}x{sc["height"]}, reference {sc["reference_spp"]} spp; solid: floor-corrected, dashed: raw'
    out.append(f'<text x="{L + pw / 2}" y="38" text-anchor="middle" font-size="11" fill="#555">{_esc(sub)}</text>')
    out.append(f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>')
    xmaj, xmin = log_ticks(x_lo, x_hi)
    ymaj, ymin = log_ticks(y_lo, y_hi)
    for v in xmin:
        out.append(f'<line x1="{X(v):.1f}" y1="{T + ph}" x2="{X(v):.1f}" y2="{T + ph - 4}" stroke="black"/>')
    for v in ymin:
        out.append(f'<line x1="{L}" y1="{Y(v):.1f}" x2="{L + 4}" y2="{Y(v):.1f}" stroke="black"/>')
    for v, lab in xmaj:
        out.append(f'<line x1="{X(v):.1f}" y1="{T}" x2="{X(v):.1f}" y2="{T + ph}" stroke="#e4e4e4"/>')
        out.append(f'<line x1="{X(v):.1f}" y1="{T + ph}" x2="{X(v):.1f}" y2="{T + ph - 8}" stroke="black"/>')
        out.append(f'<text x="{X(v):.1f}" y="{T + ph + 18}" text-anchor="middle">{_esc(lab)}</text>')
    for v, lab in ymaj:
        out.append(f'<line x1="{L}" y1="{Y(v):.1f}" x2="{L + pw}" y2="{Y(v):.1f}" stroke="#e4e4e4"/>')
        out.append(f'<line x1="{L}" y1="{Y(v):.1f}" x2="{L + 8}" y2="{Y(v):.1f}" stroke="black"/>')
        out.append(f'<text x="{L - 6}" y="{Y(v) + 4:.1f}" text-anchor="end">{_esc(lab)}</text>')
    out.append(f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>')
    out.append(f'<text x="{L + pw / 2}" y="{H - 18}" text-anchor="middle" font-size="13">render time (s)</text>')
    out.append(f'<text x="20" y="{T + ph / 2}" text-anchor="middle" font-size="13" '
               f'transform="rotate(-90 20 {T + ph / 2})">relMSE</text>')
    if y_lo < sc["floor"] < y_hi:
        y = Y(sc["floor"])
        out.append(f'<line x1="{L}" y1="{y:.1f}" x2="{L + pw}" y2="{y:.1f}" stroke="#888" stroke-dasharray="2,3"/>')
        out.append(f'<text x="{L + pw - 4}" y="{y - 4:.1f}" text-anchor="end" font-size="10" fill="#666">'
                   f'reference noise floor</text>')
    tgt = sc.get("target")
    if tgt and tgt.get("relmse_corrected") and y_lo < tgt["relmse_corrected"] < y_hi:
        y = Y(tgt["relmse_corrected"])
        out.append(f'<line x1="{L}" y1="{y:.1f}" x2="{L + pw}" y2="{y:.1f}" stroke="#c9a400" stroke-dasharray="6,4"/>')
        out.append(f'<text x="{L + 4}" y="{y - 4:.1f}" font-size="10" fill="#9a7d00">target: {tgt["renderer"]} '
                   f'at {tgt["spp"]} spp</text>')
    for name, pc, pr in series:
        col = COLORS.get(name, "black")
        if len(pr) > 1:
            d = " ".join(f"{X(t):.1f},{Y(e):.1f}" for t, e, _ in pr)
            out.append(f'<polyline points="{d}" fill="none" stroke="{col}" stroke-width="1.2" '
                       f'stroke-dasharray="5,4" opacity="0.6"/>')
        for t, e, _ in pr:
            out.append(f'<circle cx="{X(t):.1f}" cy="{Y(e):.1f}" r="2.5" fill="white" stroke="{col}" opacity="0.7"/>')
        if len(pc) > 1:
            d = " ".join(f"{X(t):.1f},{Y(e):.1f}" for t, e, _ in pc)
            out.append(f'<polyline points="{d}" fill="none" stroke="{col}" stroke-width="2"/>')
        for t, e, spp in pc:
            out.append(f'<circle cx="{X(t):.1f}" cy="{Y(e):.1f}" r="3.5" fill="{col}"/>')
            out.append(f'<text x="{X(t) + 5:.1f}" y="{Y(e) - 5:.1f}" font-size="9" fill="{col}">{spp}</text>')
    # legend
    lx, ly = L + pw + 15, T + 10
    out.append(f'<text x="{lx}" y="{ly}" font-weight="bold">renderer</text>')
    for i, (name, _, _) in enumerate(series):
        y = ly + 20 + 20 * i
        col = COLORS.get(name, "black")
        out.append(f'<line x1="{lx}" y1="{y - 4}" x2="{lx + 24}" y2="{y - 4}" stroke="{col}" stroke-width="2"/>')
        out.append(f'<circle cx="{lx + 12}" cy="{y - 4}" r="3.5" fill="{col}"/>')
        out.append(f'<text x="{lx + 30}" y="{y}">{_esc(name)}</text>')
    y = ly + 20 + 20 * len(series) + 6
    out.append(f'<text x="{lx}" y="{y}" font-size="10" fill="#555">labels: spp</text>')
    for i, (k, ent) in enumerate(sc.get("ratios", {}).items()):
        if ent.get("value") is not None:
            out.append(f'<text x="{lx}" y="{y + 22 + 30 * i}" font-size="10">time ratio {_esc(k)}</text>')
            out.append(f'<text x="{lx}" y="{y + 35 + 30 * i}" font-size="10">at target: {ent["value"]:.3g} '
                       f'({ent["method"]})</text>')
    out.append("</svg>")
    Path(path).write_text("\n".join(out) + "\n")


def _g(v, nd=3):
    return "–" if v is None else f"{v:.{nd}g}"


def write_markdown(res, path):
    m = res["machine"]
    lines = ["# spektral vs Mitsuba 3: time to reach a given error", "",
             f"Generated by `benches/time_vs_error/run.py` on {res['date']} (see README.md for the method).", "",
             f"- CPU: {m['cpu_model']}, {m['cores']} logical cores",
             f"- load average before {m['loadavg_before']}, after {m['loadavg_after']}",
             f"- {res['versions'].get('spektral')} (git {res['versions'].get('git')}), "
             f"Mitsuba {res['versions'].get('mitsuba')}",
             f"- spp: {', '.join(map(str, res['spps']))}; wall time of the whole run {res['total_seconds']:.0f} s", "",
             "## Time ratio at equal error", "",
             "Time spektral needs divided by the time Mitsuba needs to reach the same floor-corrected relMSE "
             f"(the level Mitsuba llvm_ad_spectral reaches at {TARGET_SPP} spp). Below 1: spektral is faster.", "",
             "| scene | target relMSE | spektral s | llvm s | scalar s | spektral / llvm | spektral / scalar |",
             "|---|---|---|---|---|---|---|"]
    for name, sc in res["scenes"].items():
        tgt = sc.get("target") or {}
        lvl = tgt.get("relmse_corrected") or tgt.get("relmse_raw")
        tt = sc.get("time_at_target", {})

        def tsec(r):
            e = tt.get(r)
            if not e:
                return "–"
            v = e["interp"] if e["interp"] is not None else e["fit"]
            return "–" if v is None else f"{v:.3g}" + ("" if e["interp"] is not None else " (fit)")

        def rat(k):
            e = sc.get("ratios", {}).get(k)
            if not e or e.get("value") is None:
                return "–"
            s = f"{e['value']:.3g}"
            if e["method"] == "fit":
                s += " (fit)"
            elif e.get("fit") is not None:
                s += f" (fit {e['fit']:.3g})"
            return s

        lines.append(f"| {name} | {_g(lvl)} | {tsec('spektral')} | {tsec('llvm_ad_spectral')} | {tsec('scalar_spectral')} "
                     f"| {rat('spektral/llvm_ad_spectral')} | {rat('spektral/scalar_spectral')} |")
    lines += ["", "(fit) = from the power-law fit instead of log-log interpolation (the target lies outside the "
              "measured range); the number in brackets after an interpolated ratio is the fit's value.", ""]
    for name, sc in res["scenes"].items():
        lines += [f"## {name}", "",
                  f"`{sc['scene_file']}`, {sc['width']}x{sc['height']}, reference `{sc['reference']}` "
                  f"({sc['reference_spp']} spp), reference noise floor {sc['floor']:.3g}. Plot: `plot_{name}.svg`.", ""]
        fl = []
        for r in RENDERERS:
            rr = sc["renderers"].get(r)
            if rr and not rr.get("ok"):
                lines.append(f"- {r}: not run ({rr.get('error')})")
            elif rr and rr.get("fit"):
                fl.append(f"{r} slope b = {rr['fit']['b']:.2f} over {rr['fit']['points']} points")
        if fl:
            lines.append("- fit ln relMSE = a − b ln t: " + "; ".join(fl) + " (b = 1 for an unbiased estimator)")
        lines += ["", "| spp | renderer | time s | relMSE raw | relMSE corrected | spektral process s |",
                  "|---|---|---|---|---|---|"]
        spps = sorted({r["spp"] for rr in sc["renderers"].values() if rr.get("ok") for r in rr["runs"]})
        for spp in spps:
            for rname in RENDERERS:
                rr = sc["renderers"].get(rname)
                if not rr or not rr.get("ok"):
                    continue
                r = next((x for x in rr["runs"] if x["spp"] == spp), None)
                if r is None:
                    continue
                ps = f"{r['process_seconds']:.3g}" if "process_seconds" in r else ""
                lines.append(f"| {spp} | {rname} | {r['seconds']:.4g} | {r['relmse_raw']:.4g} | "
                             f"{_g(r.get('relmse_corrected'), 4)} | {ps} |")
        lines.append("")
    Path(path).write_text("\n".join(lines) + "\n")


# ------------------------------------------------------------------------------------------------
# main
# ------------------------------------------------------------------------------------------------
def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenes", help=f"comma-separated scene names (default: {','.join(DEFAULT_SCENES)})")
    p.add_argument("--spp", help=f"comma-separated spp values (default: {','.join(map(str, DEFAULT_SPPS))})")
    p.add_argument("--quick", action="store_true",
                   help=f"smoke test: spp {','.join(map(str, QUICK_SPPS))}, scene {QUICK_SCENE} (unless --scenes/--spp)")
    p.add_argument("--renderers", default=",".join(RENDERERS), help="subset of " + ",".join(RENDERERS))
    p.add_argument("--no-build", action="store_true", help="skip `cargo build --release`")
    p.add_argument("--out-dir", default=str(HERE), help="where results.json/.md and plots go (default: here)")
    p.add_argument("--min-time", type=float, default=0.5,
                   help="repeat a timing (other seeds) until the repeats add up to this many seconds (default 0.5)")
    p.add_argument("--max-repeats", type=int, default=5, help="at most this many timed renders per point (default 5)")
    p.add_argument("--min-images", type=int, default=3,
                   help="at least this many independent renders per point; relMSE is their mean (default 3)")
    p.add_argument("--keep-images", help="copy the rendered images (EXR/NPY) into this folder")
    p.add_argument("--define", action="append", default=[], metavar="KEY=VALUE",
                   help="scene parameter for both renderers (spektral -D, Mitsuba load_file keyword)")
    # internal: Mitsuba child process
    p.add_argument("--child", help=argparse.SUPPRESS)
    p.add_argument("--scene-file", help=argparse.SUPPRESS)
    p.add_argument("--out", help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.spp:
        a.spps = [int(x) for x in a.spp.split(",") if x]
    else:
        a.spps = QUICK_SPPS if a.quick else DEFAULT_SPPS
    return a


def main():
    a = parse_args()
    if a.child:
        return child_main(a)
    bootstrap()
    import mitsuba as mi
    import numpy as np

    mi.set_variant("scalar_rgb")  # only for reading EXRs here; renders run in child processes
    t_start = time.perf_counter()
    scenes = [s for s in (a.scenes.split(",") if a.scenes else ([QUICK_SCENE] if a.quick else DEFAULT_SCENES)) if s]
    renderers = [r for r in a.renderers.split(",") if r]
    for r in renderers:
        if r not in RENDERERS:
            raise SystemExit(f"unknown renderer {r}; choose from {RENDERERS}")
    manifest = json.loads(MANIFEST.read_text())
    for s in scenes:
        if s not in manifest["scenes"]:
            raise SystemExit(f"scene {s} is not in {MANIFEST}")

    if "spektral" in renderers and not a.no_build:
        log("cargo build --release")
        subprocess.check_call(["cargo", "build", "--release"], cwd=REPO)
    if "spektral" in renderers and not BIN.exists():
        raise SystemExit(f"{BIN} is missing (run without --no-build)")
    spk_version = None
    if BIN.exists():
        spk_version = subprocess.run([str(BIN), "--version"], capture_output=True, text=True).stdout.strip()

    res = {
        "generator": "benches/time_vs_error/run.py",
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "machine": {"cpu_model": cpu_model(), "cores": os.cpu_count(), "platform": platform.platform(),
                    "loadavg_before": loadavg()},
        "versions": {"spektral": spk_version, "git": git_rev(), "mitsuba": mi.__version__,
                     "numpy": np.__version__, "python": platform.python_version()},
        "relmse_definition": "mean((a-b)^2/(b^2+0.01)) over all pixels and channels, b = reference",
        "floor_definition": "mean(var/(b^2+0.01)), var = variance of the reference mean (var.exr / hi_var.exr); "
                            "relmse_corrected = relmse_raw - floor",
        "timing": f"each point: at least {a.min_images} independent renders (different seeds), more until their "
                  f"times add up to {a.min_time} s, at most {a.max_repeats}; seconds = median time, relmse_raw = "
                  "mean relMSE of these images. spektral: render time from its "
                  "summary line; process_seconds: whole process (perf_counter). Mitsuba: mi.render + numpy "
                  "conversion (+ dr.sync_thread for llvm), after a same-spp warm-up render for llvm.",
        "seeds": {"first_image": f"{SEED_ERROR} + spp index", "llvm_warmup": f"{SEED_WARMUP} + spp index",
                  "further_images": f"{SEED_REPEAT} + 100*repeat + spp index"},
        "target_definition": f"corrected relMSE of llvm_ad_spectral at {TARGET_SPP} spp "
                             "(scalar_spectral if llvm is unavailable)",
        "ratio_definition": "time(spektral) / time(Mitsuba variant) to reach the target relMSE; 'interp' = "
                            "log-log linear interpolation along each curve, 'fit' = power-law fit "
                            "ln relMSE = a - b ln t over points with corrected relMSE > floor",
        "spps": a.spps,
        "scenes": {},
    }
    work_root = Path(tempfile.mkdtemp(prefix="spektral-tve-"))
    try:
        for name in scenes:
            entry = manifest["scenes"][name]
            scene_file = REPO / entry["scene_file"]
            ref_path, var_path, ref_spp = reference_paths(name, entry)
            ref, ref_ch = read_exr(mi, np, ref_path)
            var, _ = read_exr(mi, np, var_path)
            floor = float(np.mean(var / (ref * ref + EPS)))
            log(f"{name}: {ref.shape[1]}x{ref.shape[0]}, reference {ref_path.relative_to(REPO)} "
                f"({ref_spp} spp), floor {floor:.3g}")
            work = work_root / name
            work.mkdir()
            sc = {"name": name, "scene_file": entry["scene_file"], "width": int(ref.shape[1]),
                  "height": int(ref.shape[0]), "channels": ref_ch,
                  "reference": str(ref_path.relative_to(REPO)), "reference_spp": ref_spp, "floor": floor,
                  "renderers": {}}
            for rname in renderers:
                la = loadavg()
                t0 = time.perf_counter()
                if rname == "spektral":
                    rr = run_spektral(scene_file, a.spps, work, a)
                else:
                    rr = run_mitsuba(rname, scene_file, a.spps, work, a)
                    if not rr.get("ok"):
                        log(f"  {rname}: not available: {rr.get('error')}")
                rr["loadavg_before"], rr["loadavg_after"] = la, loadavg()
                rr["block_seconds"] = round(time.perf_counter() - t0, 2)
                for r in rr.get("runs", []):
                    errs, means, bad = [], [], 0
                    for k in range(len(r["times"])):
                        if rname == "spektral":
                            img, ch = read_exr(mi, np, work / f"spektral_{r['spp']}_{k}.exr")
                            if ch != ref_ch:
                                raise SystemExit(f"{name}: spektral channels {ch} != reference {ref_ch}")
                        else:
                            img = np.load(work / f"{rname}_{r['spp']}_{k}.npy").astype(np.float64)
                            if img.ndim == 2:
                                img = img[..., None]
                        if img.shape != ref.shape:
                            raise SystemExit(f"{name}: {rname} image shape {img.shape} != reference {ref.shape}")
                        nb = int(np.sum(~np.isfinite(img)))
                        if nb:
                            bad += nb
                            img = np.where(np.isfinite(img), img, 0.0)
                        errs.append(relmse(np, img, ref))
                        means.append([float(x) for x in img.reshape(-1, img.shape[-1]).mean(axis=0)])
                    if bad:
                        r["nonfinite_values"] = bad
                    r["images"] = len(errs)
                    r["relmse_raw_each"] = errs
                    r["relmse_raw"] = float(np.mean(errs))
                    r["relmse_raw_stderr"] = float(np.std(errs, ddof=1) / math.sqrt(len(errs))) if len(errs) > 1 else None
                    c = r["relmse_raw"] - floor
                    r["relmse_corrected"] = c if c > 0 else None
                    r["image_mean"] = [float(x) for x in np.mean(means, axis=0)]
                sc["renderers"][rname] = rr
            sc["reference_image_mean"] = [float(x) for x in ref.reshape(-1, ref.shape[-1]).mean(axis=0)]
            analyse_scene(sc)
            for k, e in sc["ratios"].items():
                log(f"  {k}: {_g(e['value'])} ({e['method']})")
            res["scenes"][name] = sc
            if a.keep_images:
                dst = Path(a.keep_images) / name
                dst.mkdir(parents=True, exist_ok=True)
                for f in work.iterdir():
                    if f.suffix in (".exr", ".npy"):
                        shutil.copy2(f, dst / f.name)
    finally:
        shutil.rmtree(work_root, ignore_errors=True)

    res["machine"]["loadavg_after"] = loadavg()
    res["total_seconds"] = round(time.perf_counter() - t_start, 1)
    out_dir = Path(a.out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "results.json").write_text(json.dumps(res, indent=1) + "\n")
    write_markdown(res, out_dir / "results.md")
    for name, sc in res["scenes"].items():
        svg_plot(sc, out_dir / f"plot_{name}.svg")
    log(f"wrote {out_dir / 'results.json'}, results.md and {len(res['scenes'])} plot(s) in {res['total_seconds']:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
