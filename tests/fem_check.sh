#!/usr/bin/env bash
# scripts/fem_check.py end to end on a coarse model: CalculiX must solve
# every mesh (the script fails otherwise), the reference must be the finest,
# the hex-dominant meshes' largest displacement must lie within HD_LIMIT of
# the reference's (the tets' within TET_LIMIT), and the conforming meshes
# must be stiffer than the reference (a conforming displacement method stores
# less strain energy than the exact solution under a given load).
#   fem_check.sh HEXGAP SCRIPTS_DIR MODEL SIZE HD_LIMIT TET_LIMIT [MODELS_DIR]
# MODEL is `builtin` or a file of MODELS_DIR (then a shared test).
# Exit 77 = skipped (no ccx, or no shared models outside CI).
set -u
HEXGAP="$1"; scripts="$2"; model="$3"; size="$4"; hd_limit="$5"; tet_limit="$6"
command -v ccx >/dev/null || { echo "CalculiX (ccx) not installed"; exit 77; }
input=builtin
if [ "$model" != builtin ]; then
  source "$(dirname "$0")/shared_models_or_skip.sh"
  shared_models_or_skip "$7"
  input="$7/$model"
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
/usr/bin/python3 "$scripts/fem_check.py" "$HEXGAP" "$input" --size "$size" --out "$dir/work" --json "$dir/fem.json" || exit 1
/usr/bin/python3 - "$dir/fem.json" "$hd_limit" "$tet_limit" <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
hd_limit, tet_limit = float(sys.argv[2]), float(sys.argv[3])
ref = r["reference"]
fail = False
for name, m in r["meshes"].items():
    if "failed" in m:
        print(f"FAIL: {name}: {m['failed']}")
        fail = True
        continue
    limit = tet_limit if name.startswith("tets") else hd_limit
    if not m["max_displacement_error"] < limit or not m["nodes"] < ref["nodes"]:
        print(f"FAIL: {name}: displacement error {m['max_displacement_error']:.3f} (limit {limit}), "
              f"{m['nodes']} nodes against the reference's {ref['nodes']}")
        fail = True
for name in ["conforming C3D8I", "tets C3D4"]:
    if not r["meshes"][name]["energy"] <= ref["energy"] * 1.001:
        print(f"FAIL: {name} stores more energy than the reference: {r['meshes'][name]['energy']} > {ref['energy']}")
        fail = True
sys.exit(1 if fail else 0)
PYEOF
