#!/usr/bin/env bash
# CLI scenarios on broken inputs: each must exit 2 with a one-line message
# naming the file, and leave no output file behind.
set -u
HEXGAP="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
expect() {  # expect CODE PATTERN -- ARGS...
  local code="$1" pattern="$2"; shift 3
  local err; err=$("$HEXGAP" "$@" 2>&1 >/dev/null); local rc=$?
  if [ "$rc" -ne "$code" ]; then echo "FAIL: hexgap $* -> exit $rc, expected $code ($err)"; fail=1; return; fi
  if ! grep -q -- "$pattern" <<<"$err"; then echo "FAIL: hexgap $*: message '$err' lacks '$pattern'"; fail=1; fi
  if [ "$code" -eq 2 ] && [ "$(grep -c . <<<"$err")" -ne 1 ]; then echo "FAIL: hexgap $*: message is not one line: $err"; fail=1; fi
}
printf 'v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n' > "$dir/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n' > "$dir/open.obj"
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$dir/tet.off"
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n' > "$dir/inward.off"
# Two overlapping tetrahedra: closed, manifold, self-intersecting.
printf 'OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.2 0.2 0.2\n1.2 0.2 0.2\n0.2 1.2 0.2\n0.2 0.2 1.2\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n' > "$dir/overlap.off"
printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n' > "$dir/trunc.off"
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n2\n1 2 3 4 0\n1 3 2 4 0\nEnd\n' > "$dir/mixed.mesh"
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 0 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n' > "$dir/flat.mesh"
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 nan 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n' > "$dir/nan.mesh"
printf 'junk' > "$dir/junk.stl"
printf 'x' > "$dir/model.xyz"

expect 2 "nan.obj:2:" -- mesh "$dir/nan.obj" -o "$dir/out_1.mesh"
expect 2 "open.obj: edge" -- mesh "$dir/open.obj" -o "$dir/out_2.mesh"
# The mesher refuses a non-finite vertex as input (exit 2, naming the line);
# the validator reads it and calls the mesh invalid (exit 3, vertices.finite).
expect 2 "nan.mesh:7:" -- mesh "$dir/nan.mesh" -o "$dir/out_nan.mesh"
expect 3 "" -- validate "$dir/nan.mesh"
expect 2 "overlap.off: the surface intersects itself" -- mesh "$dir/overlap.off" -o "$dir/out_3.mesh"
expect 2 "trunc.off" -- mesh "$dir/trunc.off" -o "$dir/out_4.mesh"
expect 2 "mixed.mesh: " -- mesh "$dir/mixed.mesh" -o "$dir/out_5.mesh"
expect 2 "flat.mesh: tet 0 is flat" -- mesh "$dir/flat.mesh" -o "$dir/out_6.mesh"
expect 2 "junk.stl" -- mesh "$dir/junk.stl" -o "$dir/out_7.mesh"
expect 2 "model.xyz: unknown input format" -- mesh "$dir/model.xyz" -o "$dir/out_8.mesh"
expect 2 "unknown output format" -- mesh "$dir/tet.off" -o "$dir/out_9.abc"
expect 2 "cannot open" -- mesh "$dir/missing.obj" -o "$dir/out_10.mesh"
expect 2 "" -- mesh --no-such-option
expect 2 "" -- validate
expect 2 "nan.obj:2:" -- surface-check "$dir/nan.obj"
expect 3 "" -- surface-check "$dir/overlap.off"
expect 2 "tet count" -- mesh "$dir/mixed.mesh" --param "$dir/tet.off" -o "$dir/out_11.mesh"
expect 2 "needs a tet mesh" -- mesh "$dir/tet.off" --param "$dir/p.txt" -o "$dir/out_12.mesh"
expect 2 "--seams 'both': expected glue or cut" -- mesh "$dir/tet.off" --seams both -o "$dir/out_14.mesh"
expect 2 "--param FILE needs a tet mesh input" -- mesh "$dir/tet.off" --param pgp3 -o "$dir/out_15.mesh"
expect 2 "--feature-angle 0.000000: expected degrees" -- mesh "$dir/tet.off" --feature-angle 0 -o "$dir/out_16.mesh"
expect 2 "--quad-max-fold 0.000000: expected degrees in" -- mesh "$dir/tet.off" --quad-max-fold 0 -o "$dir/out_17.mesh"
expect 2 "--quad-min-angle 90.000000: expected degrees in" -- mesh "$dir/tet.off" --quad-min-angle 90 -o "$dir/out_18.mesh"
expect 2 "--hex-min-dihedral -1.000000: expected degrees in" -- mesh "$dir/tet.off" --hex-min-dihedral -1 -o "$dir/out_19.mesh"
expect 2 "--fill 'hexes': expected tetgen or recombine" -- mesh "$dir/tet.off" --fill hexes -o "$dir/out_20.mesh"
expect 2 "--patch-angle 95.000000: expected degrees in" -- mesh "$dir/tet.off" --patch-angle 95 -o "$dir/out_21.mesh"
expect 2 "--patch-inset 0.500000: expected a fraction of a cell" -- mesh "$dir/tet.off" --patch-inset 0.5 -o "$dir/out_22.mesh"
expect 2 "--push '1.5': expected a scaled Jacobian in" -- mesh "$dir/tet.off" --push 1.5 -o "$dir/out_23.mesh"
expect 2 "--push 'never': expected a scaled Jacobian" -- mesh "$dir/tet.off" --push never -o "$dir/out_24.mesh"
# A writable report path that fails: no partial file.
expect 2 "report.json: cannot write there" -- mesh "$dir/tet.off" -o "$dir/out_13.mesh" --report "$dir/nodir/report.json"
for f in "$dir"/out_*; do
  [ -e "$f" ] || continue
  echo "FAIL: output left behind: $f"; fail=1
done
ls "$dir" | grep -q tmp- && { echo "FAIL: temporary file left behind"; fail=1; }

# Good inputs: the inward tet is re-oriented and says so; exit 0 and valid output.
err=$("$HEXGAP" mesh "$dir/inward.off" -o "$dir/good.mesh" 2>&1); rc=$?
[ $rc -eq 0 ] || { echo "FAIL: inward.off -> $rc: $err"; fail=1; }
grep -q "flipped" <<<"$err" || { echo "FAIL: re-orientation not reported: $err"; fail=1; }
"$HEXGAP" validate -q --allow-hybrid "$dir/good.mesh" || { echo "FAIL: output of inward.off is not valid"; fail=1; }
# surface-check's JSON: the overlapping tetrahedra intersect in facet pairs, named.
"$HEXGAP" surface-check -q "$dir/overlap.off" --report "$dir/sc.json"; rc=$?
[ $rc -eq 3 ] || { echo "FAIL: surface-check overlap.off -> $rc"; fail=1; }
/usr/bin/python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
assert isinstance(r['intersecting_pairs'], int) and r['intersecting_pairs'] > 0, r
assert len(r['pairs']) == r['intersecting_pairs'] and all(len(p) == 2 for p in r['pairs']), r
" "$dir/sc.json" || { echo "FAIL: surface-check report"; fail=1; }
"$HEXGAP" surface-check -q "$dir/tet.off" --report "$dir/sc2.json" || { echo "FAIL: surface-check tet.off"; fail=1; }
"$HEXGAP" --help | grep -q "Examples" || { echo "FAIL: --help lacks examples"; fail=1; }
"$HEXGAP" --version | grep -q "hexgap" || { echo "FAIL: --version"; fail=1; }

if [ $fail -eq 0 ]; then echo "cli_bad_inputs: 1 passed, 0 failed"; else echo "cli_bad_inputs: 0 passed, 1 failed"; fi
exit $fail
