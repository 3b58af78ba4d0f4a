#!/usr/bin/env python3
"""Time Mitsuba 3 on scenes/cornell-box.xml (128x128, max_depth 8) and print JSON.

    python reference/bench_mitsuba.py [--out reference/bench_mitsuba.json] [--variants ...]

Run it with a python that has mitsuba (e.g. the .venv made by reference/render.py).
`llvm_ad_*` variants need libllvm (apt-get install libllvm19).

Each variant runs in a fresh subprocess. The timed region is mi.render() plus forcing the
result to host memory (numpy conversion; for llvm also dr.sync_thread()); scene loading is
timed separately. For every spp the render is run twice (different seeds): for llvm the
first run includes tracing + LLVM compilation (JIT); Dr.Jit's on-disk kernel cache is made
cold by pointing HOME at an empty temporary folder, so "first" really includes compiling.
The machine load average and the process CPU time are recorded because other jobs may share
the CPU: with a busy machine, wall time is inflated; process CPU seconds / cpu_count is a
lower bound for the wall time on an idle machine.
"""

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCENE = HERE.parent / "scenes" / "cornell-box.xml"
SPPS = [1024, 256]


def child(variant, spps):
    import drjit as dr
    import mitsuba as mi
    import numpy as np

    mi.set_variant(variant)
    t0 = time.perf_counter()
    scene = mi.load_file(str(SCENE))
    t_load = time.perf_counter() - t0
    res = {"variant": variant, "load_seconds": round(t_load, 3), "runs": []}
    seed = 0
    for spp in spps:
        for which in ("first", "second"):
            la0 = os.getloadavg()[0]
            c0 = time.process_time()
            t0 = time.perf_counter()
            img = mi.render(scene, seed=seed, spp=spp)
            a = np.array(img)
            dr.sync_thread()
            dt = time.perf_counter() - t0
            cpu = time.process_time() - c0
            seed += 1
            res["runs"].append(
                {
                    "spp": spp,
                    "run": which,
                    "seconds": round(dt, 3),
                    "process_cpu_seconds": round(cpu, 3),
                    "image_mean_rgb": [float(x) for x in a.reshape(-1, a.shape[-1]).mean(0)],
                    "loadavg_1min_before": la0,
                }
            )
    print(json.dumps(res))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out")
    ap.add_argument("--variants", nargs="+", default=["scalar_spectral", "llvm_ad_spectral"])
    ap.add_argument("--child")
    args = ap.parse_args()
    if args.child:
        child(args.child, SPPS)
        return
    import mitsuba as mi

    out = {
        "scene": "scenes/cornell-box.xml",
        "resolution": [128, 128],
        "max_depth": 8,
        "mitsuba_version": mi.__version__,
        "python": platform.python_version(),
        "cpu_count": os.cpu_count(),
        "platform": platform.platform(),
        "date_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "variants": {},
    }
    for v in args.variants:
        with tempfile.TemporaryDirectory() as home:
            env = dict(os.environ, HOME=home)
            p = subprocess.run(
                [sys.executable, __file__, "--child", v], env=env, capture_output=True, text=True
            )
        if p.returncode != 0:
            out["variants"][v] = {"error": p.stderr[-2000:]}
            continue
        out["variants"][v] = json.loads(p.stdout.strip().splitlines()[-1])
    text = json.dumps(out, indent=1)
    print(text)
    if args.out:
        Path(args.out).write_text(text + "\n")


if __name__ == "__main__":
    main()
