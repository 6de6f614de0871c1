#!/usr/bin/python3
# One row of docs/results/scale_large.json from a run of scripts/bench_large.sh:
# WORK holds tets.json (the generated input's report), time (/usr/bin/time
# -f "%e %M"), log (hexgap's stage lines) and run.json (its report).
#   scripts/scale_row.py WORK TET_SIZE COMMIT ROOT
import collections, datetime, json, os, re, sys
work, size, commit, root = sys.argv[1:]
wall, kib = open(f"{work}/time").read().split()[-2:]
stages = collections.defaultdict(float)
for line in open(f"{work}/log"):
    m = re.match(r"\[hexgap\] (.+?)\s+([0-9.]+) s  \(peak ([0-9]+) MiB\)$", line.rstrip())
    if m:
        stages[m.group(1)] += float(m.group(2))
run = json.load(open(f"{work}/run.json"))
row = {"tet_size": size, "tets": json.load(open(f"{work}/tets.json"))["counts"]["tet"], "wall_s": float(wall),
       "peak_mib": int(kib) / 1024, "stages_s": dict(stages), "kept": run["auto"]["kept"] if "auto" in run else None,
       "candidates": run.get("auto", {}).get("candidates", []),
       "hex_volume_share": run["hex_volume_share"], "boundary_quad_area_share": run["boundary_quad_area_share"],
       "commit": commit, "date": datetime.date.today().isoformat(), "command": f"scripts/bench_large.sh {size}"}
path = f"{root}/docs/results/scale_large.json"
rows = json.load(open(path))["rows"] if os.path.exists(path) else []
rows = [r for r in rows if r["tet_size"] != size] + [row]
rows.sort(key=lambda r: r["tets"])
json.dump({"rows": rows}, open(path, "w"), indent=1)
print(f"{row['tets']:>10,d} tets  {row['wall_s']:8.1f} s  {row['peak_mib']:8.0f} MiB  "
      f"{100 * row['hex_volume_share']:.1f}% / {100 * row['boundary_quad_area_share']:.1f}%")
