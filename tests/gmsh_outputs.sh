#!/usr/bin/env bash
# Shared group: hexgap validate judges meshes made by another program, Debian's
# gmsh 4.8: (1) its all-hex subdivision of fandisk (Mesh.SubdivisionAlgorithm=2),
# known to contain inverted hexes -> exit 3 with cells.positive failing;
# (2) a tet mesh with pyramids on a quad-meshed box -> valid; (3) the same
# box saved by gmsh in 4.1 binary reads as its ASCII file does; (4) gmsh
# reads hexgap's binary and ASCII .msh of fandisk to the same node and
# element counts as hexgap's own stats.
set -u
HEXGAP="$1"; MODELS="$2"
source "$(dirname "${BASH_SOURCE[0]}")/shared_models_or_skip.sh"
shared_models_or_skip "$MODELS"
command -v gmsh >/dev/null || { echo "FAIL: gmsh is not installed (scripts/install-deps.sh installs it)"; exit 1; }
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cd "$dir"
fail=0
/usr/bin/python3 -c "import meshio, sys; meshio.write('fandisk.stl', meshio.read(sys.argv[1]))" "$MODELS/fandisk.off"
cat > allhex.geo <<'GEO'
Merge "fandisk.stl";
ClassifySurfaces{Pi/4, 1, 0};
CreateGeometry;
Surface Loop(1) = Surface{:};
Volume(1) = {1};
Mesh.SubdivisionAlgorithm = 2;
Mesh.MeshSizeMax = 0.5;
Mesh.MshFileVersion = 4.1;
GEO
cat > pyramids.geo <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.RecombineAll = 1;
Mesh.MeshSizeMax = 0.25;
Mesh.MshFileVersion = 4.1;
GEO
timeout 300 gmsh -3 allhex.geo -o allhex.msh > gmsh1.log 2>&1 || { echo "FAIL: gmsh all-hex"; tail -5 gmsh1.log; exit 1; }
timeout 300 gmsh -3 pyramids.geo -o pyramids.msh > gmsh2.log 2>&1 || { echo "FAIL: gmsh pyramids"; tail -5 gmsh2.log; exit 1; }
"$HEXGAP" validate -q allhex.msh --report allhex.json; rc=$?
[ $rc -eq 3 ] || { echo "FAIL: gmsh's all-hex fandisk: exit $rc, expected 3"; fail=1; }
/usr/bin/python3 - allhex.json <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
assert r["summary"]["cells"]["hex"] > 1000, r["summary"]
failed = {c["id"]: c for c in r["checks"] if c["verdict"] != "pass"}
assert "cells.positive" in failed, failed.keys()
print("gmsh all-hex fandisk: %d hexes, %d inverted (first: %s)" % (r["summary"]["cells"]["hex"], failed["cells.positive"]["count"], failed["cells.positive"]["examples"][0]))
PY
"$HEXGAP" validate -q pyramids.msh --report pyramids.json || { echo "FAIL: gmsh's tet+pyramid box is not valid"; fail=1; }
/usr/bin/python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
assert r['summary']['cells']['pyramid'] > 0 and r['summary']['cells']['tet'] > 0, r['summary']
print('gmsh tets + pyramids: valid, %d pyramids' % r['summary']['cells']['pyramid'])" pyramids.json || fail=1
timeout 300 gmsh -3 pyramids.geo -bin -o pyramids_bin.msh > gmsh3.log 2>&1 || { echo "FAIL: gmsh binary"; exit 1; }
head -c 40 pyramids_bin.msh | grep -qa "4.1 1 8" || { echo "FAIL: gmsh did not write 4.1 binary"; fail=1; }
"$HEXGAP" stats -q pyramids.msh --report ascii_stats.json && "$HEXGAP" stats -q pyramids_bin.msh --report bin_stats.json ||
  { echo "FAIL: hexgap cannot read gmsh's binary .msh"; fail=1; }
/usr/bin/python3 -c "
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
# gmsh's ASCII coordinates carry 16 digits, its binary ones all 17: volumes agree to rounding.
assert a['cells'] == b['cells'] and a['vertices'] == b['vertices'], (a['cells'], b['cells'])
assert abs(a['volume'] - b['volume']) <= 1e-12 * abs(a['volume']), (a['volume'], b['volume'])
print('gmsh binary .msh: read as its ASCII twin')" ascii_stats.json bin_stats.json || fail=1
timeout 600 "$HEXGAP" mesh -q "$MODELS/fandisk.off" -o fandisk.msh --encoding binary -o fandisk_bin.msh --report run.json ||
  { echo "FAIL: hexgap mesh fandisk"; exit 1; }
for f in fandisk.msh fandisk_bin.msh; do
  cat > count.py <<'PY'
import sys
import gmsh
gmsh.initialize(["gmsh", "-v", "0"])
gmsh.open(sys.argv[1])
nodes = len(gmsh.model.mesh.getNodes()[0])
types, tags, _ = gmsh.model.mesh.getElements(3)
print(nodes, sum(len(t) for t in tags))
gmsh.finalize()
PY
  got=$(/usr/bin/python3 count.py "$f" 2>/dev/null) || { echo "FAIL: gmsh cannot open hexgap's $f"; fail=1; continue; }
  want=$(/usr/bin/python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))['summary']
print(r['vertices'], r['cell_count'])" run.json)
  [ "$got" = "$want" ] || { echo "FAIL: gmsh reads $f as '$got', hexgap wrote '$want'"; fail=1; }
done
[ $fail -eq 0 ] && echo "gmsh reads hexgap's ASCII and binary .msh of fandisk"
if [ $fail -eq 0 ]; then echo "gmsh_outputs: 1 passed, 0 failed"; else echo "gmsh_outputs: 0 passed, 1 failed"; fi
exit $fail
