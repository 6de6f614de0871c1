#!/usr/bin/env bash
# Proves that a change kept the pipeline's behaviour: meshes the built-in part
# and three shared models with two builds (Release) and compares the hashes of
# their sorted cells (scripts/cells_hash.py) and their JSON reports, timings
# and memory aside.
#   scripts/same_cells.sh OLD NEW [SHARED_DIR]
# OLD and NEW are hexgap binaries, or folders recorded by
#   scripts/same_cells.sh --record DIR HEXGAP [SHARED_DIR]
# so that a baseline is meshed once for several comparisons.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py=/usr/bin/python3
record=""
if [ "${1:-}" = --record ]; then record="$2"; shift 2; set -- "$1" "$1" "${2:-}"; fi
old="$1" new="$2" shared="${3:-$root/../shared/data}"
inputs=("" "$shared/models/hexme_s07c_notch.vtk" "$shared/models/fandisk.off" "$shared/models/bunny.off")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

# mesh BIN_OR_DIR NAME INPUT DEST: DEST.mesh and DEST.json
mesh() {
  if [ -d "$1" ]; then cp "$1/$2.mesh" "$4.mesh"; cp "$1/$2.json" "$4.json"; return; fi
  # shellcheck disable=SC2086
  "$1" mesh -q $3 -o "$4.mesh" --report "$4.json"
}

# The two reports' differences, timings, memory and output paths aside; a
# key only one of them has is named (a report that gained a section is the
# same run), a value that differs is shown.
compare_reports() {
  "$py" - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    for k in ("stages", "total_seconds", "peak_rss_kib", "outputs"):
        d.pop(k, None)
only = sorted(set(a) ^ set(b))
if only:
    print("  keys in one report only: " + ", ".join(only))
diff = [k for k in sorted(set(a) & set(b)) if a[k] != b[k]]
for k in diff:
    print(f"  {k}: {json.dumps(a[k])[:300]} -> {json.dumps(b[k])[:300]}")
sys.exit(1 if diff else 0)
PY
}

status=0
for input in "${inputs[@]}"; do
  name=$(basename "${input:-builtin}"); name="${name%.*}"
  if [ -n "$record" ]; then
    mkdir -p "$record"; mesh "$old" "$name" "$input" "$record/$name"; echo "recorded $name"; continue
  fi
  mesh "$old" "$name" "$input" "$work/$name.old"
  mesh "$new" "$name" "$input" "$work/$name.new"
  a=$("$py" "$root/scripts/cells_hash.py" "$work/$name.old.mesh" | cut -d' ' -f1)
  b=$("$py" "$root/scripts/cells_hash.py" "$work/$name.new.mesh" | cut -d' ' -f1)
  if [ "$a" = "$b" ]; then echo "same cells: $name ($a)"; else echo "DIFFERENT cells: $name ($a against $b)"; status=1; fi
  if compare_reports "$work/$name.old.json" "$work/$name.new.json" >"$work/$name.diff"; then
    echo "same report: $name"; cat "$work/$name.diff"
  else
    echo "DIFFERENT report: $name"; cat "$work/$name.diff"; status=1
  fi
done
exit $status
