#!/usr/bin/env bash
# hexgap mesh MODEL with every default (the hex edge included): the output
# is valid (the exact validator, hybrid interfaces allowed), at least
# MIN_SHARE of its volume is in hexes, as the report says and as meshio
# (Debian's, system Python) recomputes from the written cells, and at least
# MIN_QUAD_SHARE of its boundary's area is in quads, as `hexgap validate`
# measures it on the written file.
#   default_figures.sh HEXGAP MODELS_DIR MODEL MIN_SHARE MIN_QUAD_SHARE   (exit 77 = skipped when absent)
set -u
HEXGAP="$1"; models="$2"; model="$3"; min_share="$4"; min_quad_share="${5:-0}"
source "$(dirname "${BASH_SOURCE[0]}")/shared_models_or_skip.sh"
shared_models_or_skip "$models"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$HEXGAP" mesh -q "$models/$model" -o "$dir/out.vtk" --report "$dir/r.json" || { echo "FAIL: mesh $model"; exit 1; }
"$HEXGAP" validate -q --allow-hybrid "$dir/out.vtk" --report "$dir/v.json" || { echo "FAIL: $model's output is not valid"; exit 1; }
/usr/bin/python3 - "$dir" "$min_share" "$model" "$min_quad_share" <<'PY'
import json, sys
import numpy as np
import meshio
d, min_share, model, min_quad_share = sys.argv[1], float(sys.argv[2]), sys.argv[3], float(sys.argv[4])
r = json.load(open(d + "/r.json"))
m = meshio.read(d + "/out.vtk")
def hex_volume(p, c):
    # 24 tets around the centroid, each face split at its mean (as hexgap's validator does)
    faces = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    ctr = p[c].mean(axis=1)
    vol = np.zeros(len(c))
    for f in faces:
        q = p[c[:, list(f)]]
        mid = q.mean(axis=1)
        for k in range(4):
            a, b = q[:, k], q[:, (k + 1) % 4]
            vol += np.einsum("ij,ij->i", np.cross(a - ctr, b - ctr), mid - ctr) / 6
    return np.abs(vol).sum()
hexes = sum(hex_volume(m.points, b.data) for b in m.cells if b.type == "hexahedron")
share = hexes / r["output_volume"]
print(f"{model}: {100 * share:.1f}% of the volume in hexes (report {100 * r['hex_volume_share']:.1f}%), hex edge {r['options']['hex_size_used']:.4g}")
# (The report divides by the validator's total volume of the cells it
# wrote; the file's decimal coordinates and the pyramids' bilinear faces
# move the last digits: within a thousandth.)
if abs(share - r["hex_volume_share"]) > 1e-3:
    sys.exit(f"FAIL: the report says {r['hex_volume_share']}, the cells {share}")
if share < min_share:
    sys.exit(f"FAIL: below {min_share}")
quads = json.load(open(d + "/v.json"))["boundary_quad_area_share"]
print(f"{model}: {100 * quads:.1f}% of the boundary's area in quads (hexgap validate)")
if quads < min_quad_share:
    sys.exit(f"FAIL: boundary quads below {min_quad_share}")
PY
