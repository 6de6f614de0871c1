#!/usr/bin/env bash
# hexgap validate on the hand-built corpus tests/data/broken/<defect>/: each
# folder's expect.txt holds "EXIT_CODE CHECK_ID" (CHECK_ID must be among the
# failed checks of the JSON report, quality checks included; "-" for none)
# and the extra arguments.
set -u
HEXGAP="$1"; DATA="$2"; VALIDATOR="$3"
fail=0; n=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for d in "$DATA"/broken/*/; do
  name=$(basename "$d"); n=$((n + 1))
  read -r code check < "$d/expect.txt"
  args=$(sed -n 2p "$d/expect.txt")
  (cd "$d" && "$HEXGAP" validate -q mesh.mesh $args --report "$tmp/$name.json"); rc=$?
  # The standalone validator (kernel + robust + io only) must agree.
  (cd "$d" && "$VALIDATOR" -q mesh.mesh $args); rc2=$?
  [ "$rc" -eq "$rc2" ] || { echo "FAIL: $name: hexgap-validate exit $rc2, hexgap validate $rc"; fail=1; }
  if [ "$rc" -ne "$code" ]; then echo "FAIL: $name: exit $rc, expected $code"; fail=1; continue; fi
  if [ "$check" != "-" ]; then
    /usr/bin/python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
failed = [c['id'] for c in r['checks'] + r.get('quality_checks', []) if c['verdict'] != 'pass']
sys.exit(0 if sys.argv[2] in failed else 1)" "$tmp/$name.json" "$check" || { echo "FAIL: $name: check $check did not fail"; fail=1; }
  fi
done
if [ $fail -eq 0 ]; then echo "validate_corpus: $n passed, 0 failed"; else echo "validate_corpus: 0 passed, 1 failed"; fi
exit $fail
