"""Benchmark of the Dask driver on this machine: scaling over 1, 2, 4 worker processes
(one thread each) on a fixed render, and the overhead of splitting, per part.

    python benches/cluster_scaling.py [--spp 256] [--parts 8]

(with the package installed: `pip install ./python`; it lives outside python/ so that the
uncompiled source package cannot shadow the installed one)

Prints one line per measurement (the README's numbers come from it)."""

import argparse
import os
import pathlib
import time

import numpy as np
from distributed import Client, LocalCluster

import spektral
import spektral.cluster

ROOT = pathlib.Path(__file__).resolve().parents[1]


def timed(f):
    t = time.perf_counter()
    out = f()
    return time.perf_counter() - t, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", default=str(ROOT / "scenes" / "cornell-box.xml"))
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--parts", type=int, default=8)
    ap.add_argument("--workers", default="1,2,4")
    args = ap.parse_args()
    scene = spektral.load_file(args.scene)
    t1, single = timed(lambda: spektral.render(scene, spp=args.spp, seed=1, threads=1))
    print(f"single process, 1 thread: {t1:.2f} s ({scene.width}×{scene.height}, {args.spp} spp)")
    for n in [int(w) for w in args.workers.split(",")]:
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                          dashboard_address=None, silence_logs=40) as cluster, \
                Client(cluster) as client:
            client.run(lambda: spektral.glass("N-BK7").nd)  # import spektral on every worker
            t, img = timed(lambda: spektral.cluster.render(
                args.scene, client, parts=args.parts, spp=args.spp, seed=1, progress=False))
            assert np.array_equal(img.array, single.array), "the cluster render differs"
            print(f"{n} worker(s), {args.parts} parts: {t:.2f} s, speed-up {t1 / t:.2f}× "
                  f"over one thread (same bits: yes)")
            if n == 1:
                # Overhead per part: many parts of a tiny render on one worker, against one.
                few, _ = timed(lambda: spektral.cluster.render(
                    args.scene, client, parts=1, spp=16, seed=1, progress=False))
                many, _ = timed(lambda: spektral.cluster.render(
                    args.scene, client, parts=16, spp=16, seed=1, progress=False))
                print(f"overhead per part (1 worker, 16 parts vs 1 of a 16-spp render): "
                      f"{(many - few) / 15 * 1000:.0f} ms")


if __name__ == "__main__":
    main()
