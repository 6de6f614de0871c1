#!/usr/bin/env bash
# Frame field + frame-aligned parameterization: time and peak memory against
# the number of tets (the built-in part at decreasing TetGen edge lengths),
# one process per size (Release).  scripts/bench_frame_field.sh [FRACTIONS...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" Release "$root/build/release" >&2
fractions=("$@")
[ ${#fractions[@]} -gt 0 ] || fractions=(0.03 0.02 0.013 0.009 0.006)
for f in "${fractions[@]}"; do
  "$root/build/release/tools/bench/hexgap_bench_frame_field" "$f"
done
