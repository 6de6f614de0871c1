#!/usr/bin/env bash
# Shared group: hexgap validate judges meshes made by another program, Debian's
# gmsh 4.8: (1) its all-hex subdivision of fandisk (Mesh.SubdivisionAlgorithm=2),
# known to contain inverted hexes -> exit 3 with cells.positive failing;
# (2) a tet mesh with pyramids on a quad-meshed box -> valid.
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
if [ $fail -eq 0 ]; then echo "gmsh_outputs: 1 passed, 0 failed"; else echo "gmsh_outputs: 0 passed, 1 failed"; fi
exit $fail
