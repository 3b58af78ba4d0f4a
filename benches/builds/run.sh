#!/usr/bin/env bash
# Two builds of spektral against each other, in one sitting (a benchmark, not a test):
#   sh benches/builds/run.sh OLD_BIN NEW_BIN [REPEAT]
# 1. `spektral bench` (Cornell box, 256 spp), REPEAT runs of each binary interleaved; the
#    median of the runs' median seconds per binary, and NEW/OLD.
# 2. Mitsuba's suite outside media (when ../shared is beside the repo), each scene at
#    64 spp with its file's integrator, both binaries interleaved REPEAT times; the render time
#    each prints (no loading), summed per binary, and the per-scene median ratio's geomean.
set -u
old=$1; new=$2; repeat=${3:-5}
cd "$(dirname "$0")/../.."
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
bench_s() { "$1" bench --repeat 1 2>/dev/null | grep -o '"median_s": *[0-9.eE+-]*' | grep -o '[0-9.eE+-]*$'; }
: > /tmp/builds.old; : > /tmp/builds.new
for i in $(seq "$repeat"); do
  bench_s "$old" >> /tmp/builds.old
  bench_s "$new" >> /tmp/builds.new
done
mo=$(median < /tmp/builds.old); mn=$(median < /tmp/builds.new)
echo "bench (Cornell box, 256 spp, median of $repeat): old $mo s, new $mn s, new/old $(awk -v a="$mn" -v b="$mo" 'BEGIN {printf "%.3f", a/b}')"
suite=../shared/mitsuba-suite/tests/scenes
[ -d "$suite" ] || exit 0
tmp=$(mktemp -d)
: > "$tmp/ratios"
for s in $(find "$suite" -name 'test_*.xml' -o -name 'scene_*.xml' | grep -v -e participating_media -e /fragments/ | sort); do
  integ=$(basename "$s" .xml | awk -F_ '{print $NF}')
  [ "$integ" = path ] || [ "$integ" = direct ] || [ "$integ" = ptracer ] || integ=path
  : > "$tmp/o"; : > "$tmp/n"
  for i in $(seq "$repeat"); do
    for side in o n; do
      bin=$old; [ $side = n ] && bin=$new
      "$bin" render "$s" -D integrator=$integ --spp 64 --seed 1 -o "$tmp/img.exr" 2>&1 \
        | grep -o 'in [0-9.]* s' | grep -o '[0-9.]*' >> "$tmp/$side"
    done
  done
  to=$(median < "$tmp/o"); tn=$(median < "$tmp/n")
  [ -n "$to" ] && [ -n "$tn" ] || { echo "$(basename "$s"): no time"; continue; }
  echo "$(basename "$s" .xml) old $to s new $tn s"
  awk -v a="$tn" -v b="$to" 'BEGIN {print a/b}' >> "$tmp/ratios"
done
awk '{l+=log($1); n++} END {if (n) printf "suite at 64 spp: geomean new/old %.3f over %d scenes\n", exp(l/n), n}' "$tmp/ratios"
rm -rf "$tmp"
