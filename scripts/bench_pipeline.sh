#!/usr/bin/env bash
# Sections 4-6 on the shared tet models with their PGP parameterizations
# (shared/data/params) and on the shared surfaces with every default and with --param axis, ff, global, pgp and pgp-nocurl, the void
# filled by TetGen (--conforming --fill tetgen: pyramids, no recombination) or, for ff, recombined (--fill recombine): share of
# volume in hexes, hex quality and time per stage, as a table (Release build).
#   scripts/bench_pipeline.sh [SHARED_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="${1:-$root/../shared/data}"
"$root/scripts/build.sh" Release "$root/build/release" >&2
hexgap="$root/build/release/tools/hexgap"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
run() {  # run NAME ARGS...
  local name="$1"; shift
  "$hexgap" mesh -q "$@" -o "$tmp/$name.mesh" --report "$tmp/$name.json"
  "$hexgap" stats -q "$tmp/$name.mesh" --report "$tmp/$name.stats.json"
  /usr/bin/python3 - "$tmp/$name.json" "$tmp/$name.stats.json" "$name" <<'PY'
import json, sys
r, q, name = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
hexq = q["quality"].get("hex", {})
stages = {s["name"]: s["seconds"] for s in r["stages"]}
total = sum(stages.values())
s3 = sum(v for k, v in stages.items() if "section 3" in k)
fill = sum(v for k, v in stages.items() if k.startswith("fill the void") or "lattice" in k)
qb = r.get("quad_dominant_boundary", {})
print(f"{name:28s} hexes {r['counts']['hex']:6d}  tets {r['counts']['tet']:7d}  pyramids {r['counts']['pyramid']:6d}  "
      f"hex volume {100 * r['hex_volume_share']:5.1f}%  SJ min {hexq.get('scaled_jacobian_min', float('nan')):.2f} "
      f"median {hexq.get('scaled_jacobian_median', float('nan')):.2f}  time {total:6.2f} s "
      f"(section 3 {s3:.2f}, extract {stages.get('extract hexes (section 4)', 0):.2f}, fill {fill:.2f})  "
      f"quads {qb.get('quads', 0)} {'used' if qb.get('used') else 'not used'}  "
      f"peak {r['peak_rss_kib'] // 1024} MiB")
PY
}
for m in octopus_low_tet hand_tet hexme_s07u_notch; do
  xz -dc "$shared/params/${m}_pgp.mesh.xz" > "$tmp/$m.mesh"
  xz -dc "$shared/params/${m}_pgp.uvw.txt.xz" > "$tmp/$m.uvw.txt"
  run "${m}_pgp" "$tmp/$m.mesh" --param "$tmp/$m.uvw.txt" --conforming --fill tetgen
done
for m in fandisk.off bunny.off rockerarm.obj fertility.off bone.obj; do
  run "${m%.*}_default" "$shared/models/$m"   # every default: the hex edge of 12,000 cubes of the volume, --param auto
  run "${m%.*}_axis" "$shared/models/$m" --param axis --size 3% --conforming --fill tetgen
done
for m in fandisk.off bunny.off rockerarm.obj fertility.off bone.obj; do
  run "${m%.*}_ff" "$shared/models/$m" --param ff --size 3% --conforming --fill tetgen
  run "${m%.*}_ff_cut" "$shared/models/$m" --param ff --seams cut --size 3% --conforming --fill tetgen
  run "${m%.*}_ff_recombine" "$shared/models/$m" --param ff --size 3% --fill recombine
done
# The global frame (one chart), with boundary patches on integers (30
# degrees) and inset by a quarter cell (40 degrees): --param auto's two
# global candidates; the inset one also without the push of the outer hexes.
for m in fandisk.off bunny.off rockerarm.obj fertility.off bone.obj; do
  run "${m%.*}_global" "$shared/models/$m" --param global --size 3%
  run "${m%.*}_global_inset" "$shared/models/$m" --param global --patch-angle 40 --patch-inset 0.25 --size 3%
  run "${m%.*}_global_inset_nopush" "$shared/models/$m" --param global --patch-angle 40 --patch-inset 0.25 --size 3% --push off
done
# PGP3D with and without curl correction; the tets as small as the hexes
# (PGP's phases need edges no longer than about a cell).
for m in fandisk.off bunny.off rockerarm.obj fertility.off bone.obj; do
  run "${m%.*}_pgp" "$shared/models/$m" --param pgp --size 3% --tet-size 3% --conforming --fill tetgen
  run "${m%.*}_pgp_nocurl" "$shared/models/$m" --param pgp-nocurl --size 3% --tet-size 3% --conforming --fill tetgen
done
run hexme_s07c_notch_pgp "$shared/models/hexme_s07c_notch.vtk" --param pgp --size 3% --conforming --fill tetgen
run hexme_s07c_notch_pgp_nocurl "$shared/models/hexme_s07c_notch.vtk" --param pgp-nocurl --size 3% --conforming --fill tetgen
run hexme_s07c_notch_ff "$shared/models/hexme_s07c_notch.vtk" --param ff --conforming --fill tetgen
run hexme_s07c_notch_ff_recombine "$shared/models/hexme_s07c_notch.vtk" --param ff --fill recombine
run hexme_s07c_notch_ff_cut "$shared/models/hexme_s07c_notch.vtk" --param ff --seams cut --conforming --fill tetgen
