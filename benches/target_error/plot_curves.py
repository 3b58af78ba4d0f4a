#!/usr/bin/env python3
"""Error against time, uniform against adaptive sampling (issue 19): renders a few golden
scenes with `spektral render --spp-max N` (uniform batches of 4 spp) and with
`--adaptive --adaptive-wavelengths` at several budgets, measures RMS ΔE2000 against the
Mitsuba reference (display sRGB: linear sRGB clipped to [0, 1], 0 EV, as the bench and
`--target-error-de`; the reference's own noise left in) and the render's CPU time (the
child process's user + system time, scene loading included), and plots one PNG per scene.

    python3 benches/target_error/plot_curves.py [--bin target/release/spektral]
        [--scenes envmap,textured-plastic,flip-normals] [--spp 32,64,128,256,512]

Needs numpy, matplotlib and OpenEXR (pip). Writes curves.csv and curves_SCENE.png here.
"""

import argparse
import csv
import json
import os
import resource
import subprocess
import tempfile
from pathlib import Path

import matplotlib
import matplotlib.ticker
import numpy as np
import OpenEXR

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

# linear sRGB → XYZ (D65), and the white (1, 1, 1) CIELAB is relative to.
M = np.array(
    [[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.0721750], [0.0193339, 0.1191920, 0.9503041]]
)
WHITE = M.sum(axis=1)


def lab(rgb):
    xyz = np.clip(np.nan_to_num(rgb), 0.0, 1.0) @ M.T / WHITE
    d = 6.0 / 29.0
    f = np.where(xyz > d**3, np.cbrt(xyz), xyz / (3 * d * d) + 4.0 / 29.0)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]), 200 * (f[..., 1] - f[..., 2])], -1)


def ciede2000(lab1, lab2):
    l1, a1, b1 = np.moveaxis(lab1, -1, 0)
    l2, a2, b2 = np.moveaxis(lab2, -1, 0)
    cbar = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2
    g = 0.5 * (1 - np.sqrt(cbar**7 / (cbar**7 + 25.0**7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    h1p = np.degrees(np.arctan2(b1, a1p)) % 360
    h2p = np.degrees(np.arctan2(b2, a2p)) % 360
    zero = c1p * c2p == 0
    dh = h2p - h1p
    dh = np.where(dh > 180, dh - 360, np.where(dh < -180, dh + 360, dh))
    dh = np.where(zero, 0, dh)
    dhh = 2 * np.sqrt(c1p * c2p) * np.sin(np.radians(dh) / 2)
    lbar, cbarp = (l1 + l2) / 2, (c1p + c2p) / 2
    hsum = h1p + h2p
    hbar = np.where(
        zero, hsum, np.where(np.abs(h1p - h2p) <= 180, hsum / 2, np.where(hsum < 360, (hsum + 360) / 2, (hsum - 360) / 2))
    )
    t = (
        1
        - 0.17 * np.cos(np.radians(hbar - 30))
        + 0.24 * np.cos(np.radians(2 * hbar))
        + 0.32 * np.cos(np.radians(3 * hbar + 6))
        - 0.20 * np.cos(np.radians(4 * hbar - 63))
    )
    dtheta = 30 * np.exp(-(((hbar - 275) / 25) ** 2))
    rc = 2 * np.sqrt(cbarp**7 / (cbarp**7 + 25.0**7))
    l50 = (lbar - 50) ** 2
    sl = 1 + 0.015 * l50 / np.sqrt(20 + l50)
    sc, sh = 1 + 0.045 * cbarp, 1 + 0.015 * cbarp * t
    rt = -np.sin(np.radians(2 * dtheta)) * rc
    x, y, z = (l2 - l1) / sl, (c2p - c1p) / sc, dhh / sh
    return np.sqrt(np.maximum(x * x + y * y + z * z + rt * y * z, 0))


def read_rgb(path):
    ch = OpenEXR.File(str(path)).channels()
    if "RGB" in ch:
        return ch["RGB"].pixels.astype(np.float64)
    return np.stack([ch[c].pixels for c in "RGB"], -1).astype(np.float64)


def render(binary, scene, spp, adaptive, seed, out):
    flags = ["--adaptive", "--adaptive-wavelengths"] if adaptive else []
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(
        [binary, "render", str(scene), "--spp-max", str(spp), "--seed", str(seed), "-o", str(out), *flags],
        check=True,
        capture_output=True,
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default=str(REPO / "target" / "release" / "spektral"))
    ap.add_argument("--scenes", default="envmap,textured-plastic,flip-normals")
    ap.add_argument("--spp", default="32,64,128,256,512")
    ap.add_argument("--plot-only", action="store_true", help="plot curves.csv as it is")
    args = ap.parse_args()
    if args.plot_only:
        with open(HERE / "curves.csv") as f:
            rows = [dict(r, cpu_s=float(r["cpu_s"]), delta_e=float(r["delta_e"])) for r in csv.DictReader(f)]
        args.scenes = ",".join(dict.fromkeys(r["scene"] for r in rows))
        plot(rows, args)
        return
    manifest = json.load(open(REPO / "reference" / "manifest.json"))["scenes"]
    spps = [int(v) for v in args.spp.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.scenes.split(","):
            entry = manifest[name]
            ref = lab(read_rgb(REPO / "reference" / name / "mean.exr"))
            for i, spp in enumerate(spps):
                # Alternately first, so a change in the machine's load falls on both.
                for adaptive in [i % 2 == 1, i % 2 == 0]:
                    out = Path(tmp) / "out.exr"
                    cpu = render(args.bin, REPO / entry["scene_file"], spp, adaptive, 7000 + i, out)
                    de = float(np.sqrt(np.mean(ciede2000(ref, lab(read_rgb(out))) ** 2)))
                    mode = "adaptive" if adaptive else "uniform"
                    rows.append({"scene": name, "mode": mode, "spp": spp, "cpu_s": cpu, "delta_e": de})
                    print(f"{name:20} {mode:8} {spp:5} spp: {cpu:.2f} CPU s, RMS ΔE2000 {de:.3f}", flush=True)
    with open(HERE / "curves.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    plot(rows, args)


def plot(rows, args):
    for name in args.scenes.split(","):
        fig, ax = plt.subplots(figsize=(4.2, 3.2), dpi=100)
        for mode, style in [("uniform", "o-"), ("adaptive", "s-")]:
            pts = sorted((r["cpu_s"], r["delta_e"]) for r in rows if r["scene"] == name and r["mode"] == mode)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=mode, ms=4)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time (s)")
        ax.set_ylabel("RMS ΔE2000 vs reference")
        ax.set_title(f"{name} ({args.spp} spp)", fontsize=9)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(HERE / f"curves_{name}.png")
        plt.close(fig)


if __name__ == "__main__":
    main()
