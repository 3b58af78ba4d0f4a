#!/usr/bin/env bash
# Tally the approximation warnings spektral gives over POV-Ray's example scenes, by cause:
# how many scenes give each (and how many warnings in all). Reads the scenes only
# (`spektral info`), so it takes seconds. Usage: tools/pov_warnings.sh [BIN] [EXAMPLES_DIR]
set -u
bin=${1:-target/release/spektral}
dir=${2:-${SPEKTRAL_POV_EXAMPLES:-/usr/share/povray-3.7/scenes}}
bin=$(realpath "$bin")
tmp=$(mktemp)
find -L "$dir" -name '*.pov' | sort | while read -r s; do
  (cd "$(dirname "$s")" && timeout 60 "$bin" info "$(basename "$s")" 2>&1 >/dev/null) |
    grep ': warning: ' | sed 's/.*: warning: //' |
    sed -E 's/^(pigment|texture) pattern `([a-z_0-9]+)`.*/\1 pattern \2/' |
    sed -E 's/<[-0-9., ]+>/<…>/g; s/ +\(.*//' |
    awk -v s="$s" '{ print s "\t" $0 }'
done > "$tmp"
echo "scenes  warnings  cause"
cut -f2 "$tmp" | sort | uniq -c | sort -rn > "$tmp.total"
sort -u "$tmp" | cut -f2 | sort | uniq -c | sort -rn | while read -r n cause; do
  total=$(awk -v c="$cause" '{ n=$1; $1=""; sub(/^ /,""); if ($0==c) print n }' "$tmp.total")
  printf '%6d  %8d  %s\n' "$n" "$total" "$cause"
done
rm -f "$tmp" "$tmp.total"
