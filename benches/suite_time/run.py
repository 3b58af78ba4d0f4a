#!/usr/bin/env python3
"""Time at equal error on Mitsuba's own render test suite: spektral against Mitsuba 3.9.1.

    python3 benches/suite_time/run.py ../shared/mitsuba-suite            # every scene outside media
    python3 benches/suite_time/run.py ../shared/mitsuba-suite --only test_arealight_path,test_spot_direct

Each scene is rendered by spektral and by Mitsuba (llvm_ad_spectral by default) with the
integrator its file name names (`-D integrator=...`, as Mitsuba's test does), at three sample
budgets (2^17, 2^19, 2^21 samples over the image), several images with different seeds per
budget. The error of a budget is the relMSE an image of it has, measured without a reference:
mean over pixels and channels of var/(ref^2 + 0.01), var = the per-pixel variance between the
independent images, ref = the suite's reference (only to normalise). Both renderers pass the
suite's Z-test on these scenes (tests/mitsuba_suite.rs), so their bias is below the noise and
the variance is the error. Times and errors then go through the analysis of
benches/time_vs_error/run.py (log-log interpolation to the error Mitsuba reaches at its middle
budget). Writes results.json and results.md next to this script.

The venv and the release build are handled as in benches/time_vs_error/run.py.
"""

import argparse
import importlib.util
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
_spec = importlib.util.spec_from_file_location("time_vs_error", REPO / "benches/time_vs_error/run.py")
tve = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(tve)

BUDGETS = [2 ** 17, 2 ** 19, 2 ** 21]
EXCLUDE = []  # every group, participating_media included (volpath, volpathmis)


def discover(root):
    """(group, name, file, integrator, reference) like src/suite.rs::discover."""
    scenes_dir = root / "tests/scenes" if (root / "tests/scenes").is_dir() else root
    out = []
    for g in sorted(p for p in scenes_dir.iterdir() if p.is_dir() and p.name not in EXCLUDE):
        for f in sorted(g.glob("*.xml")):
            name = f.stem
            if not name.startswith(("test_", "scene_")) or "_" not in name:
                continue
            base, integrator = name.rsplit("_", 1)
            out.append((g.name, name, f, integrator, g / "refs" / f"{base}_ref_spectral.exr"))
    return out


def image(mi, np, path_or_npy):
    if str(path_or_npy).endswith(".npy"):
        a = np.load(path_or_npy).astype(np.float64)
    else:
        a, _ = tve.read_exr(mi, np, path_or_npy)
    if a.ndim == 2:
        a = a[..., None]
    return a[..., :3]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("suite", help="checkout of Mitsuba's scenes (the folder holding tests/scenes)")
    p.add_argument("--only", help="comma-separated scene names")
    p.add_argument("--renderers", default="spektral,llvm_ad_spectral")
    p.add_argument("--images", type=int, default=3, help="independent images per budget (default 3)")
    p.add_argument("--no-build", action="store_true")
    p.add_argument("--out-dir", default=str(HERE))
    a = p.parse_args()
    tve.bootstrap(__file__)
    import mitsuba as mi
    import numpy as np

    mi.set_variant("scalar_rgb")
    renderers = [r for r in a.renderers.split(",") if r]
    scenes = discover(Path(a.suite).resolve())
    if a.only:
        want = set(a.only.split(","))
        scenes = [s for s in scenes if s[1] in want]
        missing = want - {s[1] for s in scenes}
        if missing:
            raise SystemExit(f"not in the suite: {', '.join(sorted(missing))}")
    if not a.no_build:
        subprocess.check_call(["cargo", "build", "--release"], cwd=REPO)
    t_start = time.perf_counter()
    res = {"generator": "benches/suite_time/run.py", "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
           "machine": {"cpu_model": tve.cpu_model(), "cores": os.cpu_count(), "loadavg_before": tve.loadavg(),
                       "nice": os.nice(0)},
           "versions": {"spektral": subprocess.run([str(tve.BIN), "--version"], capture_output=True,
                                                   text=True).stdout.strip(),
                        "git": tve.git_rev(), "mitsuba": mi.__version__},
           "error_definition": "mean over pixels and channels of var/(ref^2+0.01), var = per-pixel variance "
                               "between independent images of one budget (the relMSE of an unbiased image)",
           "scenes": {}}
    work_root = Path(tempfile.mkdtemp(prefix="spektral-suite-time-"))
    try:
        for group, name, file, integrator, ref_path in scenes:
            ref = image(mi, np, ref_path)
            h, w = ref.shape[:2]
            spps = sorted({max(1, round(b / (w * h))) for b in BUDGETS})
            args = argparse.Namespace(min_time=0.0, max_repeats=a.images, min_images=a.images,
                                      define=[f"integrator={integrator}"])
            tve.log(f"{group}/{name}: {w}x{h}, spp {spps}")
            work = work_root / name
            work.mkdir()
            sc = {"name": name, "group": group, "scene_file": str(file), "width": w, "height": h,
                  "floor": 0.0, "reference_spp": None, "reference": str(ref_path), "renderers": {}}
            for rname in renderers:
                rr = (tve.run_spektral(file, spps, work, args) if rname == "spektral"
                      else tve.run_mitsuba(rname, file, spps, work, args))
                if not rr.get("ok"):
                    tve.log(f"  {rname}: failed: {rr.get('error')}")
                for r in rr.get("runs", []):
                    ext = "exr" if rname == "spektral" else "npy"
                    imgs = np.stack([image(mi, np, work / f"{rname}_{r['spp']}_{k}.{ext}")
                                     for k in range(len(r["times"]))])
                    bad = int(np.sum(~np.isfinite(imgs)))
                    imgs = np.where(np.isfinite(imgs), imgs, 0.0)
                    var = np.var(imgs, axis=0, ddof=1)
                    r["nonfinite_values"] = bad
                    r["relmse_corrected"] = float(np.mean(var / (ref * ref + tve.EPS)))
                    r["relmse_raw"] = float(np.mean([tve.relmse(np, im, ref) for im in imgs]))
                    r["image_mean"] = [float(x) for x in imgs.reshape(-1, 3).mean(axis=0)]
                sc["renderers"][rname] = rr
            tve.analyse_scene(sc)
            for k, e in sc["ratios"].items():
                tve.log(f"  {k}: {tve._g(e['value'])} ({e['method']})")
            res["scenes"][name] = sc
            shutil.rmtree(work, ignore_errors=True)
    finally:
        shutil.rmtree(work_root, ignore_errors=True)
    res["machine"]["loadavg_after"] = tve.loadavg()
    res["total_seconds"] = round(time.perf_counter() - t_start, 1)
    out = Path(a.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(res, indent=1) + "\n")
    write_markdown(res, out / "results.md")
    tve.log(f"wrote {out / 'results.md'} in {res['total_seconds']:.0f} s")


def write_markdown(res, path):
    m = res["machine"]
    lines = ["# Mitsuba's render test suite: spektral's time against Mitsuba's at equal error", "",
             f"Generated by `benches/suite_time/run.py` on {res['date']} (method in its docstring).", "",
             f"- CPU: {m['cpu_model']}, {m['cores']} logical cores, nice {m['nice']}; load average before "
             f"{m['loadavg_before']}, after {m['loadavg_after']}",
             f"- {res['versions']['spektral']} (git {res['versions']['git']}), Mitsuba {res['versions']['mitsuba']}",
             f"- wall time {res['total_seconds']:.0f} s", "",
             "Time spektral needs to reach the error Mitsuba reaches at its middle budget (2^19 samples), divided "
             "by Mitsuba's time; below 1 spektral is faster. Efficiency = 1/(error·time) at the largest budget.", "",
             "| scene | size | spp | target relMSE | spektral s | Mitsuba s | spektral / Mitsuba |",
             "|---|---|---|---|---|---|---|"]
    ratios = []
    for name, sc in res["scenes"].items():
        tt = sc.get("time_at_target", {})
        tgt = sc.get("target") or {}
        other = tgt.get("renderer")
        ent = sc.get("ratios", {}).get(f"spektral/{other}") or {}

        def t(r):
            e = tt.get(r) or {}
            v = e.get("interp") if e.get("interp") is not None else e.get("fit")
            return "–" if v is None else f"{v:.3g}"

        v = ent.get("value")
        if v:
            ratios.append(v)
        spps = "/".join(str(r["spp"]) for r in sc["renderers"].get("spektral", {}).get("runs", []))
        lines.append(f"| {sc['group']}/{name} | {sc['width']}×{sc['height']} | {spps} | "
                     f"{tve._g(tgt.get('relmse_corrected'))} | {t('spektral')} | {t(other)} | "
                     f"{tve._g(v)}{' (fit)' if ent.get('method') == 'fit' else ''} |")
    if ratios:
        gm = math.exp(sum(math.log(x) for x in ratios) / len(ratios))
        lines += ["", f"Geometric mean of the ratios over {len(ratios)} scenes: {gm:.3g} "
                      f"(min {min(ratios):.3g}, max {max(ratios):.3g})."]
    lines += ["", "## Points", "", "| scene | renderer | spp | time s (median) | relMSE (variance) | relMSE vs ref |",
              "|---|---|---|---|---|---|"]
    for name, sc in res["scenes"].items():
        for rname, rr in sc["renderers"].items():
            for r in rr.get("runs", []):
                lines.append(f"| {name} | {rname} | {r['spp']} | {r['seconds']:.4g} | "
                             f"{tve._g(r.get('relmse_corrected'), 4)} | {tve._g(r.get('relmse_raw'), 4)} |")
    Path(path).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    sys.exit(main())
