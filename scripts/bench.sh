#!/usr/bin/env bash
# Builds Release and runs the robust-core benchmarks, then prints the medians
# and the ratios hexgap / CGAL. Extra arguments go to Google Benchmark.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" Release "$root/build/release" >&2
out="$(mktemp)"
"$root/build/release/tools/bench/hexgap_bench_robust" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json "$@" > "$out"
/usr/bin/python3 - "$out" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["benchmarks"]
med = {r["run_name"]: r["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[r["time_unit"]]
       for r in runs if r.get("aggregate_name") == "median"}
for name, ms in med.items():
    print(f"{name:48s} {ms:10.3f} ms (median of 5)")
def ratio(a, b, what):
    if a in med and b in med:
        print(f"ratio {what}: {med[a] / med[b]:.2f}")
print()
ratio("BM_SelfIntersection_hexgap/0/real_time", "BM_SelfIntersection_cgal/0/real_time", "self-intersection 100k / CGAL self_intersections")
ratio("BM_SelfIntersection_hexgap/0/real_time", "BM_DoesSelfIntersect_cgal/0/real_time", "self-intersection 100k / CGAL does_self_intersect")
ratio("BM_SelfIntersection_hexgap/1/real_time", "BM_SelfIntersection_cgal/1/real_time", "self-intersection 1.1M / CGAL self_intersections")
ratio("BM_SelfIntersection_hexgap/1/real_time", "BM_DoesSelfIntersect_cgal/1/real_time", "self-intersection 1.1M / CGAL does_self_intersect")
ratio("BM_SelfIntersection_hexgap_quads/real_time", "BM_SelfIntersection_cgal/0/real_time", "50k quads (both diagonals) / CGAL on the 100k triangles")
ratio("BM_Hausdorff_hexgap/real_time", "BM_Hausdorff_cgal_bounded_error/real_time", "certified Hausdorff / CGAL bounded_error_Hausdorff")
PY
rm -f "$out"
