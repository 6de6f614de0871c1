#!/usr/bin/env bash
# Time and memory against the input's size (issue #20): the built-in part
# tetrahedralized at each tet size (`--param none`), then meshed with every
# default and the hex edge equal to the tet size, RUNS times each; the
# medians of the wall time and of each stage, and the peak memory, go to
# docs/results/scale.json and a log-log plot docs/img/scale.png
# (scripts/plot_scale.py, with scripts/bench_large.sh's rows beside).
#   scripts/bench_scale.sh [RUNS] [TET_SIZES...]   (sizes as --tet-size: 6% 4% ...)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-3}"; shift || true
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(6% 4% 2.7% 1.8% 1.2%)
"$root/scripts/build.sh" Release "$root/build/release" >&2
hexgap="$root/build/release/tools/hexgap"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
. "$root/scripts/provenance.sh"
for s in "${sizes[@]}"; do
  "$hexgap" mesh -q --param none --tet-size "$s" -o "$work/tets_$s.mesh" --report "$work/tets_$s.json"
  for r in $(seq 1 "$runs"); do
    /usr/bin/time -f "%e %M" -o "$work/time_${s}_$r" "$hexgap" mesh -q "$work/tets_$s.mesh" --size "$s" \
      -o "$work/out_${s}_$r.mesh" --report "$work/run_${s}_$r.json"
    echo "bench_scale: $s run $r done" >&2
  done
done
/usr/bin/python3 - "$work" "$runs" "$commit" "$root" "${sizes[@]}" <<'PY'
import json, statistics, sys, datetime, collections
work, runs, commit, root, sizes = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
rows = []
for s in sizes:
    tets = json.load(open(f"{work}/tets_{s}.json"))["counts"]["tet"]
    walls, mems, stages = [], [], collections.defaultdict(list)
    for r in range(1, runs + 1):
        wall, kib = open(f"{work}/time_{s}_{r}").read().split()[-2:]
        walls.append(float(wall)); mems.append(int(kib) / 1024)
        per = collections.defaultdict(float)
        for st in json.load(open(f"{work}/run_{s}_{r}.json"))["stages"]:
            per[st["name"]] += st["seconds"]
        for k, v in per.items():
            stages[k].append(v)
    last = json.load(open(f"{work}/run_{s}_{runs}.json"))
    rows.append({"tet_size": s, "tets": tets, "runs": runs, "wall_median_s": statistics.median(walls),
                 "peak_mib_median": statistics.median(mems),
                 "stages_median_s": {k: statistics.median(v) for k, v in stages.items()},
                 "hex_volume_share": last["hex_volume_share"], "boundary_quad_area_share": last["boundary_quad_area_share"]})
out = {"commit": commit, "date": datetime.date.today().isoformat(),
       "command": "scripts/bench_scale.sh " + str(runs) + " " + " ".join(sizes), "rows": rows}
json.dump(out, open(f"{root}/docs/results/scale.json", "w"), indent=1)
for r in rows:
    print(f"{r['tets']:>9,d} tets  {r['wall_median_s']:7.1f} s  {r['peak_mib_median']:7.0f} MiB  "
          f"{100 * r['hex_volume_share']:.1f}% / {100 * r['boundary_quad_area_share']:.1f}%")
PY
/usr/bin/python3 "$root/scripts/plot_scale.py" "$root"
