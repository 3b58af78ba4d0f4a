#!/bin/sh
# Issue 4's benchmark: 1M-triangle mesh, BVH build, 128x128 at 16 spp; spektral beside
# Mitsuba 3.9.1 (scalar_spectral and llvm_ad_spectral). Peak RSS from /usr/bin/time -v.
#   sh benches/mesh_1m/run.sh            (from the repository root; release build)
set -e
OUT=${OUT:-target/bench-mesh-1m}
PY=${PY:-.venv/bin/python}  # the venv reference/render.py makes (mitsuba + numpy)
python3 benches/mesh_1m/make_scene.py "$OUT"
cargo build --release -q
BIN=${CARGO_TARGET_DIR:-target}/release/spektral
peak() { grep "Maximum resident" "$1" | awk '{print $6/1024 " MB"}'; }
wall() { grep "Elapsed (wall" "$1" | awk '{print $8}'; }
/usr/bin/time -v "$BIN" info "$OUT/scene.xml" > /dev/null 2> "$OUT/info.time"
echo "spektral info (parse + PLY + BVH): wall $(wall "$OUT/info.time"), peak RSS $(peak "$OUT/info.time")"
/usr/bin/time -v "$BIN" render "$OUT/scene.xml" -o "$OUT/spektral.exr" 2> "$OUT/render.time"
grep rendered "$OUT/render.time"
echo "spektral render (all of it): wall $(wall "$OUT/render.time"), peak RSS $(peak "$OUT/render.time")"
for v in scalar_spectral llvm_ad_spectral; do
  /usr/bin/time -v "$PY" benches/mesh_1m/mitsuba_bench.py $v "$OUT/scene.xml" 2> "$OUT/$v.time" | tail -1
  echo "mitsuba $v: wall $(wall "$OUT/$v.time"), peak RSS $(peak "$OUT/$v.time")"
done
