#!/usr/bin/env bash
# scripts/fem_check.py end to end on a coarse built-in part: CalculiX must
# solve every mesh (the script fails otherwise), the reference must be the
# finest, the hex-dominant mesh's largest displacement must lie within 10%
# of the reference's (the tets' within 20%), and the conforming meshes must
# be stiffer than the reference (a conforming displacement method stores
# less strain energy than the exact solution under a given load).
#   fem_check.sh HEXGAP SCRIPTS_DIR      (exit 77 = skipped without ccx)
set -u
HEXGAP="$1"; scripts="$2"
command -v ccx >/dev/null || { echo "CalculiX (ccx) not installed"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
/usr/bin/python3 "$scripts/fem_check.py" "$HEXGAP" builtin --size 12% --out "$dir/work" --json "$dir/fem.json" || exit 1
/usr/bin/python3 - "$dir/fem.json" <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
ref = r["reference"]
fail = False
for name, m in r["meshes"].items():
    if "failed" in m:
        print(f"FAIL: {name}: {m['failed']}")
        fail = True
        continue
    limit = 0.20 if name.startswith("tets") else 0.10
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
