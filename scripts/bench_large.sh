#!/usr/bin/env bash
# Large inputs (issue #20: 2M and 10M tets), one run each: the built-in part
# tetrahedralized at each tet size (`--param none`), then meshed with every
# default, the hex edge too (so the output stays near 12,000 hexes while the
# input grows). The wall time, peak memory (/usr/bin/time, the largest of
# hexgap and its TetGen children) and every stage's seconds from the log
# (summed over `auto`'s candidates, which the report does not list) replace
# that size's row of docs/results/scale_large.json; docs/img/scale.png is
# redrawn. A 10M-tet run takes most of an hour and about 15 GB here.
#   scripts/bench_large.sh TET_SIZE...   (as --tet-size: 0.53% 0.31%)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -gt 0 ] || { echo "usage: $0 TET_SIZE..." >&2; exit 2; }
"$root/scripts/build.sh" Release "$root/build/release" >&2
hexgap="$root/build/release/tools/hexgap"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
. "$root/scripts/provenance.sh"
for s in "$@"; do
  "$hexgap" mesh -q --param none --tet-size "$s" -o "$work/tets.mesh" --report "$work/tets.json"
  /usr/bin/time -f "%e %M" -o "$work/time" "$hexgap" mesh "$work/tets.mesh" -o "$work/out.vtu" \
    --report "$work/run.json" 2> "$work/log"
  /usr/bin/python3 "$root/scripts/scale_row.py" "$work" "$s" "$commit" "$root"
  echo "bench_large: $s done" >&2
done
/usr/bin/python3 "$root/scripts/plot_scale.py" "$root"
