#!/usr/bin/env bash
# Every shared model meshed with every default (issue #20: a user iterating
# on a part should wait at most 20 s), RUNS times each, one run at a time:
# the median wall time, the median seconds of the frame field, of the
# integer-grid maps and of the rest, the median peak memory and the two
# shares, to docs/results/models.json, rendered as docs/results/models.md
# by scripts/render_models.py. A model that hexgap refuses (a broken input
# of the validation corpus) is listed with its exit code.
#   scripts/bench_models.sh [RUNS] [SHARED_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-3}"
shared="${2:-$root/../shared/data}"
[ -d "$shared/models" ] || { echo "bench_models: no $shared/models" >&2; exit 2; }
"$root/scripts/build.sh" Release "$root/build/release" >&2
hexgap="$root/build/release/tools/hexgap"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
. "$root/scripts/provenance.sh"
models=()
for f in "$shared"/models/*; do
  case "$f" in *.off|*.obj|*.stl|*.ply|*.vtk|*.mesh|*.msh) models+=("$f") ;; esac
done
for f in "${models[@]}"; do
  name="$(basename "$f")"
  for r in $(seq 1 "$runs"); do
    rc=0
    /usr/bin/time -f "%e %M" -o "$work/$name.$r.time" "$hexgap" mesh "$f" -o "$work/$name.$r.mesh" \
      --report "$work/$name.$r.json" 2> "$work/$name.$r.err" || rc=$?
    echo "$rc" > "$work/$name.$r.rc"
    echo "bench_models: $name run $r exit $rc" >&2
    [ "$rc" = 0 ] || break  # a refused input is refused every time
  done
done
/usr/bin/python3 - "$work" "$runs" "$commit" "$machine" "$root/docs/results/models.json" "${models[@]}" <<'PY'
import datetime, json, os, re, statistics, sys
work, runs, commit, machine, out = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
rows = []
for path in sys.argv[6:]:
    name = os.path.basename(path)
    rc = int(open(f"{work}/{name}.1.rc").read())
    row = {"model": name, "command": f"hexgap mesh ../shared/data/models/{name}", "exit_code": rc}
    if rc != 0:
        err = open(f"{work}/{name}.1.err").read().strip().splitlines()
        row["message"] = err[-1].replace(path, name) if err else ""
        rows.append(row)
        continue
    wall, peak, field, maps, rest = [], [], [], [], []
    for r in range(1, runs + 1):
        seconds, kib = open(f"{work}/{name}.{r}.time").read().split()
        wall.append(float(seconds))
        peak.append(int(kib) / 1024)
        rep = json.load(open(f"{work}/{name}.{r}.json"))
        # Every candidate's stages are in the log (the report keeps the kept one's).
        st = [(m.group(1).strip(), float(m.group(2))) for line in open(f"{work}/{name}.{r}.err")
              if (m := re.match(r"\[hexgap\] (?!progress:)(.+?)\s+([0-9.]+) s  \(peak", line))]
        f = sum(s for n, s in st if n.startswith("frame field"))
        m = sum(s for n, s in st if n.startswith("parameterization"))
        field.append(f)
        maps.append(m)
        rest.append(sum(s for _, s in st) - f - m)
    info = rep.get("input_info", {})
    row.update({"runs": runs, "input": f"{info['tets']:,} tets" if "tets" in info else f"{info.get('facets', 0):,} triangles",
                "cells": rep["counts"],
                "wall_seconds": wall, "median_seconds": statistics.median(wall),
                "median_frame_field_seconds": statistics.median(field), "median_map_seconds": statistics.median(maps),
                "median_other_seconds": statistics.median(rest), "median_peak_mib": statistics.median(peak),
                "map_kept": rep.get("auto", {}).get("kept", rep.get("parameterization_used", "")),
                "hex_volume_share": rep["hex_volume_share"], "boundary_quad_area_share": rep["boundary_quad_area_share"]})
    rows.append(row)
json.dump({"commit": commit, "date": datetime.date.today().isoformat(), "machine": machine,
           "script": f"scripts/bench_models.sh {runs}", "rows": rows}, open(out, "w"), indent=1)
print(f"wrote {out}")
PY
/usr/bin/python3 "$root/scripts/render_models.py" "$root/docs/results/models.json" "$root/docs/results/models.md"
