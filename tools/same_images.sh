#!/usr/bin/env bash
# Refactoring check: two spektral binaries must give the same bits. Renders every scene we
# ship (golden, scenes/, Mitsuba's suite outside media when ../shared is beside the repo) at
# a low spp with a fixed seed, converts each to Mitsuba XML and POV, and prints `info`;
# then compares every output byte for byte. Usage: tools/same_images.sh OLD_BIN NEW_BIN
set -u
old=$1; new=$2
cd "$(dirname "$0")/.."
out=${OUT:-target/same-images}
rm -rf "$out"; mkdir -p "$out/old" "$out/new"
scenes=$(ls scenes/golden/*.xml scenes/*.xml scenes/*.pov)
if [ -d ../shared/mitsuba-suite/tests ]; then
  scenes="$scenes $(find ../shared/mitsuba-suite/tests -name '*.xml' | grep -v -e participating_media -e /fragments/ -e '/ref' | sort)"
fi
n=0; differ=0
for s in $scenes; do
  name=$(echo "$s" | sed 's#[/.]#_#g')
  for side in old new; do
    bin=$old; [ $side = new ] && bin=$new
    d="$out/$side"
    "$bin" render "$s" --spp 4 --seed 7 --threads 2 --batches 4 -o "$d/$name.exr" --variance "$d/$name.var.exr" >"$d/$name.render.log" 2>&1
    echo "exit $?" >>"$d/$name.render.log"
    "$bin" convert "$s" -o "$d/$name.conv.xml" >"$d/$name.convx.log" 2>&1; echo "exit $?" >>"$d/$name.convx.log"
    "$bin" convert "$s" -o "$d/$name.conv.pov" >"$d/$name.convp.log" 2>&1; echo "exit $?" >>"$d/$name.convp.log"
    "$bin" info "$s" >"$d/$name.info" 2>&1; echo "exit $?" >>"$d/$name.info"
    # Logs name the side's folder and the speed: neither is the binary's output proper.
    sed -i -E "s#$d/#OUT/#g; s/[0-9.]+ [MK]? ?samples\/s//g; s/ in [0-9.]+ ?m?s / in T /g" "$d/$name".*log
  done
  n=$((n+1))
done
# Compare everything the two sides wrote (mesh files written by convert included).
( cd "$out/old" && find . -type f | sort ) > "$out/files.old"
( cd "$out/new" && find . -type f | sort ) > "$out/files.new"
if ! diff -q "$out/files.old" "$out/files.new" >/dev/null; then
  echo "different sets of output files:"; diff "$out/files.old" "$out/files.new" | head -20; differ=$((differ+1))
fi
while read -r f; do
  [ -f "$out/new/$f" ] || continue
  if ! cmp -s "$out/old/$f" "$out/new/$f"; then
    echo "differs: $f"; differ=$((differ+1))
  fi
done < "$out/files.old"
echo "$n scenes, $(wc -l < "$out/files.old") outputs, $differ differ"
[ $differ -eq 0 ]
