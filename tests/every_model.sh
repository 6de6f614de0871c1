#!/usr/bin/env bash
# One shared model end to end with the CLI: `hexgap mesh MODEL` with the
# default pipeline at a coarse hex edge and one parameterization (the
# global frame with inset patches, the one `auto` keeps most often), so
# that all 26 models fit in the suite's time. The output must pass the
# exact validator (hybrid interfaces allowed), hold some of its volume in
# hexes, and keep every hex's scaled Jacobian at least 0.5 (recomputed from
# the written cells with meshio, system Python). The defect model must be
# refused with exit code 2 and a message naming the file and the vertices.
#   every_model.sh HEXGAP MODELS_DIR MODEL   (exit 77 = skipped when absent)
set -u
HEXGAP="$1"; models="$2"; model="$3"
source "$(dirname "${BASH_SOURCE[0]}")/shared_models_or_skip.sh"
shared_models_or_skip "$models"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args=(mesh -q "$models/$model" --size 4% --param global --patch-angle 35 --patch-inset 0.25 -o "$dir/out.vtk" --report "$dir/r.json")
if [[ "$model" == defect_* ]]; then
  "$HEXGAP" "${args[@]}" 2> "$dir/err"; rc=$?
  [ "$rc" = 2 ] || { echo "FAIL: $model: exit $rc, expected 2"; cat "$dir/err"; exit 1; }
  grep -q "$model: vertices [0-9]* and [0-9]* have identical coordinates" "$dir/err" \
    || { echo "FAIL: $model: unexpected message"; cat "$dir/err"; exit 1; }
  [ ! -e "$dir/out.vtk" ] || { echo "FAIL: $model: an output was written"; exit 1; }
  echo "$model: refused as expected: $(cat "$dir/err")"
  exit 0
fi
"$HEXGAP" "${args[@]}" || { echo "FAIL: mesh $model"; exit 1; }
"$HEXGAP" validate -q --allow-hybrid "$dir/out.vtk" || { echo "FAIL: $model's output is not valid"; exit 1; }
/usr/bin/python3 - "$dir" "$model" <<'PY'
import json, sys
import numpy as np
import meshio
d, model = sys.argv[1], sys.argv[2]
r = json.load(open(d + "/r.json"))
m = meshio.read(d + "/out.vtk")
hexes = [b.data for b in m.cells if b.type == "hexahedron"]
if not hexes or sum(len(h) for h in hexes) == 0:
    sys.exit(f"FAIL: {model}: no hex")
c = np.concatenate(hexes)
p = m.points
# The validator's scaled Jacobian: per corner, the determinant of the three
# unit edge vectors (kernel/cells.h corner order), the minimum over corners.
corners = [(0, 1, 3, 4), (1, 2, 0, 5), (2, 3, 1, 6), (3, 0, 2, 7), (4, 7, 5, 0), (5, 4, 6, 1), (6, 5, 7, 2), (7, 6, 4, 3)]
sj = np.full(len(c), np.inf)
for o, a, b, e in corners:
    u = [p[c[:, k]] - p[c[:, o]] for k in (a, b, e)]
    u = [x / np.linalg.norm(x, axis=1)[:, None] for x in u]
    sj = np.minimum(sj, np.einsum("ij,ij->i", np.cross(u[0], u[1]), u[2]))
share = r["hex_volume_share"]
print(f"{model}: {len(c)} hexes, {100 * share:.1f}% of the volume, scaled Jacobian min {sj.min():.3f}, median {np.median(sj):.3f}")
if not share > 0:
    sys.exit(f"FAIL: {model}: no volume in hexes")
if sj.min() < 0.5 - 1e-6:
    sys.exit(f"FAIL: {model}: a hex at scaled Jacobian {sj.min()}")
PY
