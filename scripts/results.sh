#!/usr/bin/env bash
# The figures of docs/results.md: meshes the built-in part, the shared
# reference parameterizations and the shared models with every default
# (Release build), validates every output with `hexgap validate`, writes one
# JSON record per run (with its commit, date, machine and the command that
# reproduces it) to docs/results/runs.json, renders docs/results.md and the
# README's picture.
#   scripts/results.sh [SHARED_DIR] [JOBS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="${1:-$root/../shared/data}"
jobs="${2:-2}"
"$root/scripts/build.sh" Release "$root/build/release" >&2
hexgap="$root/build/release/tools/hexgap"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
. "$root/scripts/provenance.sh"
date="$(date -u +%Y-%m-%d)"

case_line() {  # NAME REFERENCE_HEX REFERENCE_QUAD INPUT ARGS... (a case; "-" for no reference figure)
  echo "$*"
}
cases() {
  case_line builtin_part - - builtin --conforming
  for m in hexme_s07u_notch hand_tet octopus_low_tet; do
    xz -dc "$shared/params/${m}_pgp.mesh.xz" > "$work/${m}_pgp.mesh"
    xz -dc "$shared/params/${m}_pgp.uvw.txt.xz" > "$work/${m}_pgp.uvw.txt"
  done
  # A 200k-tet map not in the repository: hexgap's own PGP map of fandisk
  # (the reference's §3-§4 on a 200k-tet map take about 70 s).
  "$hexgap" mesh -q "$shared/models/fandisk.off" --param none --tet-size 1.5% -o "$work/fandisk_tets.mesh"
  "$hexgap" mesh -q "$work/fandisk_tets.mesh" --param pgp --save-param "$work/fandisk_tets_pgp.uvw.txt" -o "$work/scratch.mesh"
  case_line fandisk_200k_own_pgp - - "$work/fandisk_tets.mesh" --param "$work/fandisk_tets_pgp.uvw.txt"
  case_line notch_reference_pgp 0.909 - "$work/hexme_s07u_notch_pgp.mesh" --param "$work/hexme_s07u_notch_pgp.uvw.txt"
  case_line hand_reference_pgp 0.108 - "$work/hand_tet_pgp.mesh" --param "$work/hand_tet_pgp.uvw.txt"
  case_line octopus_reference_pgp 0.0 - "$work/octopus_low_tet_pgp.mesh" --param "$work/octopus_low_tet_pgp.uvw.txt"
  case_line fandisk 0.755 - "$shared/models/fandisk.off"
  case_line bunny 0.898 0.22 "$shared/models/bunny.off"
  case_line rocker_arm - 0.48 "$shared/models/rockerarm.obj"
  case_line fertility 0.799 - "$shared/models/fertility.off"
  case_line bone 0.70 - "$shared/models/bone.obj"
  case_line hexme_s07c_notch - - "$shared/models/hexme_s07c_notch.vtk"
}

run_case() {  # the arguments of one case line
  local name="$1" ref_hex="$2" ref_quad="$3" input="$4"; shift 4
  local in_args=("$input")
  [ "$input" = builtin ] && in_args=()
  local shown="hexgap mesh ${in_args[*]} $*"
  shown="${shown//$work\//work\/}"
  shown="${shown//$shared\//..\/shared\/data\/}"
  "$hexgap" mesh -q "${in_args[@]}" "$@" -o "$work/$name.mesh" --report "$work/$name.json" || { echo "$name: mesh failed" >&2; return 1; }
  local valid=true
  "$hexgap" validate -q --allow-hybrid "$work/$name.mesh" --report "$work/$name.validation.json" || valid=false
  /usr/bin/python3 - "$work/$name.json" "$work/$name.validation.json" "$name" "$ref_hex" "$ref_quad" "$valid" "$shown" \
      "$commit" "$date" "$machine" > "$work/$name.record.json" <<'PY'
import json, sys
r, v = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
name, ref_hex, ref_quad, valid, command, commit, date, machine = sys.argv[3:11]
hexq = r["quality"].get("hex", {})
ref = lambda x: None if x == "-" else float(x)
print(json.dumps({
    "name": name, "command": command, "commit": commit, "date": date, "machine": machine,
    "valid": valid == "true", "cells": r["counts"], "hex_volume_share": v["summary"]["hex_volume_share"],
    "boundary_quad_area_share": v["boundary_quad_area_share"], "hexes_on_boundary": v["hexes_on_boundary"],
    "reference_hex_volume_share": ref(ref_hex), "reference_boundary_quad_area_share": ref(ref_quad),
    "hex_scaled_jacobian_min": hexq.get("scaled_jacobian_min"), "hex_scaled_jacobian_median": hexq.get("scaled_jacobian_median"),
    "seconds": r["total_seconds"], "peak_mib": r["peak_rss_kib"] / 1024,
    "parameterization": r["auto"]["kept"] if r["auto"] else
        (("hexgap's PGP, from a file" if "own_pgp" in name else "the reference's PGP") if ".uvw.txt" in command else (r["options"]["param"] or ("axis" if name == "builtin_part" else "auto"))),
    "auto": r["auto"], "transitions": r["transitions"], "tets": r["input_info"].get("tets"),
    "stages": [{"name": x["name"], "seconds": x["seconds"]} for x in r["stages"]],
    "quality": r["quality"],
}))
PY
  echo "$name done" >&2
}
export -f run_case
export hexgap work shared commit date machine

# The loop runs in the pipeline's subshell: it waits for its own jobs.
cases | {
  while read -r line; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
    # shellcheck disable=SC2086
    run_case $line &
  done
  wait
}
mkdir -p "$root/docs/results" "$root/docs/img"
/usr/bin/python3 - "$work" "$root/docs/results/runs.json" <<'PY'
import glob, json, sys
records = [json.load(open(f)) for f in sorted(glob.glob(sys.argv[1] + "/*.record.json"))]
json.dump(records, open(sys.argv[2], "w"), indent=1)
PY
/usr/bin/python3 "$root/scripts/render_results.py" "$root/docs/results/runs.json" "$root/docs/results.md"
/usr/bin/python3 "$root/scripts/render_picture.py" "$work/notch_reference_pgp.mesh" "$root/docs/img/notch_reference_pgp.png" \
  --azim 35 --elev 25 --title "HexMe notch from the reference's PGP map, cut at 55% (hexgap $commit)"
echo "wrote docs/results/runs.json, docs/results.md, docs/img/notch_reference_pgp.png" >&2
