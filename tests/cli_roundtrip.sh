#!/usr/bin/env bash
# hexgap mesh to every output format, then independent readers: Debian's
# meshio (system Python) must find the counts of the JSON report, gmsh must
# load the .msh, and hexgap validate must accept every file.
#   cli_roundtrip.sh HEXGAP builtin
#   cli_roundtrip.sh HEXGAP shared MODELS_DIR   (exit 77 = skipped when absent)
set -u
HEXGAP="$1"; mode="$2"; models="${3:-}"
PY=/usr/bin/python3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
inputs=()
if [ "$mode" = shared ]; then
  source "$(dirname "${BASH_SOURCE[0]}")/shared_models_or_skip.sh"
  shared_models_or_skip "$models"
  inputs=("$models/fandisk.off" "$models/hexme_s07c_notch.vtk" "$models/octopus_low_tet.mesh" "$models/rockerarm.obj")
else
  inputs=("")
fi
fail=0
for in in "${inputs[@]}"; do
  name=$(basename "${in:-builtin}")
  out="$dir/$name"
  # The shared models at 3% of the diagonal (the former default): this test
  # is about the formats, and default_figures.sh runs the default size.
  args=(mesh -q); [ -n "$in" ] && args+=("$in" --size 3%)
  "$HEXGAP" "${args[@]}" -o "$out.mesh" -o "$out.msh" -o "$out.vtu" -o "$out.vtk" -o "$out.inp" --report "$out.json" || { echo "FAIL: mesh $name"; fail=1; continue; }
  for ext in mesh msh vtu vtk; do
    "$HEXGAP" validate -q --allow-hybrid "$out.$ext" || { echo "FAIL: $name.$ext is not valid"; fail=1; }
  done
  "$PY" - "$out" <<'PYEOF' || fail=1
import json, sys
import meshio
base = sys.argv[1]
report = json.load(open(base + ".json"))
want = report["counts"]
names = {"tetra": "tet", "hexahedron": "hex", "wedge": "prism", "pyramid": "pyramid"}
for ext in ["mesh", "msh", "vtu", "vtk"]:
    m = meshio.read(base + "." + ext)
    got = {"tet": 0, "hex": 0, "prism": 0, "pyramid": 0}
    for block in m.cells:
        if block.type in names:
            got[names[block.type]] += len(block.data)
    if got != want:
        print(f"FAIL: meshio reads {got} from {ext}, the report says {want}")
        sys.exit(1)
    if len(m.points) != report["summary"]["vertices"]:
        print(f"FAIL: meshio reads {len(m.points)} points from {ext}")
        sys.exit(1)
# Abaqus: pyramids are C3D8 collapsed onto the apex (meshio reads them as
# hexahedra whose last four nodes are one), every cell in E_ALL's sets, and the
# boundary surface and node sets present.
m = meshio.read(base + ".inp")
got = {"tet": 0, "hex": 0, "prism": 0, "pyramid": 0}
for block in m.cells:
    for c in block.data.tolist():
        kind = names[block.type]
        if kind == "hex" and len(set(c[4:])) == 1:
            kind = "pyramid"
        got[kind] += 1
if got != want or len(m.points) != report["summary"]["vertices"]:
    print(f"FAIL: meshio reads {got} and {len(m.points)} points from inp, the report says {want}")
    sys.exit(1)
if "N_BOUNDARY" not in m.point_sets or not {"E_ALL", "E_HEX"} <= set(m.cell_sets):
    print(f"FAIL: inp sets {sorted(m.point_sets)} {sorted(m.cell_sets)}")
    sys.exit(1)
# Another program's binary legacy VTK (meshio, version 5.1) must read back in hexgap.
m = meshio.read(base + ".mesh")
meshio.write(base + ".bin.vtk", m, binary=True)
PYEOF
  "$HEXGAP" stats -q "$out.bin.vtk" --report "$out.bin.json" || { echo "FAIL: hexgap cannot read meshio's binary VTK"; fail=1; }
  "$PY" -c "
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert a['cells'] == b['counts'], (a['cells'], b['counts'])
" "$out.bin.json" "$out.json" || { echo "FAIL: binary VTK counts differ"; fail=1; }
  if command -v gmsh >/dev/null; then
    # gmsh's coherence check calls two elements duplicates when their
    # barycenters coincide, whatever their dimension: a boundary quad and the
    # tet that fills the gap between its two triangulations (same four
    # vertices) are flagged although both belong there. That one message is
    # accepted only when a check of our own finds no two elements of the same
    # dimension on one vertex set; any other error fails.
    gmsh -check "$out.msh" > "$dir/gmsh.log" 2>&1 || true
    grep -q "Done reading" "$dir/gmsh.log" || { echo "FAIL: gmsh cannot load $name.msh"; cat "$dir/gmsh.log"; fail=1; }
    if grep "Error" "$dir/gmsh.log" | grep -qv "duplicate element"; then
      echo "FAIL: gmsh reports errors on $name.msh"; cat "$dir/gmsh.log"; fail=1
    elif grep -q "duplicate element" "$dir/gmsh.log"; then
      "$PY" - "$out.msh" <<'PYEOF' || { echo "FAIL: duplicate elements in $name.msh"; fail=1; }
import sys
from collections import Counter
import meshio
m = meshio.read(sys.argv[1])
dim = {"triangle": 2, "quad": 2, "tetra": 3, "pyramid": 3, "wedge": 3, "hexahedron": 3}
seen = Counter()
for block in m.cells:
    for c in block.data.tolist():
        seen[(dim[block.type], frozenset(c))] += 1
dups = [k for k, n in seen.items() if n > 1]
if dups:
    print(f"{len(dups)} element vertex sets repeated within one dimension, e.g. {sorted(dups[0][1])}")
    sys.exit(1)
PYEOF
    fi
  fi
done
if [ $fail -eq 0 ]; then echo "cli_roundtrip: 1 passed, 0 failed"; else echo "cli_roundtrip: 0 passed, 1 failed"; fi
# PGP3D's parameterization written with --save-param and read back with
# --param gives the same mesh (counts and volume share), and both are valid.
if [ "$mode" = shared ]; then
  notch="$models/hexme_s07c_notch.vtk"
  "$HEXGAP" mesh -q "$notch" --param pgp-nocurl --size 3% --save-param "$dir/pgp.txt" -o "$dir/pgp.mesh" --report "$dir/pgp.json" \
    || { echo "FAIL: mesh --param pgp-nocurl"; fail=1; }
  "$HEXGAP" mesh -q "$notch" --param "$dir/pgp.txt" --size 3% -o "$dir/pgp_read.mesh" --report "$dir/pgp_read.json" \
    || { echo "FAIL: mesh --param (saved PGP)"; fail=1; }
  for f in pgp pgp_read; do
    "$HEXGAP" validate -q --allow-hybrid "$dir/$f.mesh" || { echo "FAIL: $f.mesh is not valid"; fail=1; }
  done
  "$PY" -c "
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert a['counts'] == b['counts'] and a['counts']['hex'] > 0, (a['counts'], b['counts'])
assert abs(a['hex_volume_share'] - b['hex_volume_share']) < 1e-12
" "$dir/pgp.json" "$dir/pgp_read.json" || { echo "FAIL: the saved PGP parameterization does not give the same mesh"; fail=1; }
fi
exit $fail
