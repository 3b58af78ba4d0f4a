#!/usr/bin/env python3
"""Times Mitsuba on the benchmark scene: load (PLY read + acceleration structure) and render
(128 x 128 at 16 spp), for one variant. Run under /usr/bin/time -v for the peak RSS.

    /work/venv/bin/python benches/mesh_1m/mitsuba_bench.py VARIANT SCENE.xml
"""
import sys
import time

import drjit as dr
import mitsuba as mi

variant, scene_path = sys.argv[1], sys.argv[2]
mi.set_variant(variant)
t0 = time.perf_counter()
scene = mi.load_file(scene_path)
t1 = time.perf_counter()
img = mi.render(scene, spp=16)
dr.eval(img)
dr.sync_thread()
t2 = time.perf_counter()
img = mi.render(scene, spp=16, seed=1)  # second render: without the JIT's first compile
dr.eval(img)
dr.sync_thread()
t3 = time.perf_counter()
samples = 128 * 128 * 16
print(f"{variant}: load+build {t1 - t0:.2f} s, render {t2 - t1:.2f} s "
      f"({samples / (t2 - t1) / 1e6:.3f} M samples/s), second render {t3 - t2:.2f} s "
      f"({samples / (t3 - t2) / 1e6:.3f} M samples/s)")
