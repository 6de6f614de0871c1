#!/usr/bin/env bash
# The main job on the built-in default: installs what is missing, builds
# (Release), meshes the built-in CAD-like part (a block with a through hole),
# validates the result and prints a short summary.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" Release "$root/build/release" >&2
hexgap="$root/build/release/tools/hexgap"
out="$root/out"
mkdir -p "$out"
"$hexgap" mesh --conforming -o "$out/builtin_part.mesh" -o "$out/builtin_part.vtu" -o "$out/builtin_part.msh" \
  --report "$out/builtin_part.report.json"
echo
# Hex quads against two void triangles are hexgap's documented hybrid interface.
"$hexgap" validate --allow-hybrid "$out/builtin_part.mesh" --report "$out/builtin_part.validation.json"
/usr/bin/python3 - "$out/builtin_part.report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
c = r["counts"]
print()
print("summary")
print(f"  cells: {c['tet']} tets, {c['pyramid']} pyramids, {c['prism']} prisms, {c['hex']} hexes")
print(f"  share of volume in hexes: {100 * r['hex_volume_share']:.1f}%")
print(f"  share of the boundary's area in quads: {100 * r['boundary_quad_area_share']:.1f}% "
      f"({r['hexes_on_boundary']} hexes with a face on it)")
print(f"  volume: input {r['input_volume']:.9g}, output {r['output_volume']:.9g}")
q = r["quad_dominant_boundary"]
if q["used"]:
    print(f"  boundary: quad-dominant, {q['quads']} quads and {q['triangles']} triangles, "
          f"certified within {q['hausdorff_certified']:.3g} of the input (Hausdorff)")
else:
    print(f"  boundary: the input's ({q['fallback']})")
print("  time per stage: " + ", ".join(f"{s['name']} {s['seconds']:.3f} s" for s in r["stages"]))
for n in r["notes"]:
    print(f"  note: {n}")
print("  outputs: " + ", ".join(r["outputs"]) + f", {sys.argv[1]}")
PY
