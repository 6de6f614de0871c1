#!/usr/bin/env bash
# The HTML report in a real browser (headless Chromium): `hexgap mesh --html`
# and `hexgap report` pages load with no script error (#status reads "ok"),
# and a screenshot of the 3D view, whole and cut by the clipping plane, is
# not blank and shows more than one cell colour. A report that is not one
# is refused (exit 2, no page). Skipped (77) without Chromium.
set -u
HEXGAP="$1"
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "html_report: no chromium, skipped"; exit 77; }
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
"$HEXGAP" mesh -q --size 6% -o "$dir/part.mesh" --report "$dir/part.json" --html "$dir/part.html" || { echo "FAIL: mesh --html"; exit 1; }
"$HEXGAP" report -q "$dir/part.json" --mesh "$dir/part.mesh" -o "$dir/again.html" || { echo "FAIL: report"; exit 1; }
chrome() { timeout 90 "$browser" --headless=new --no-sandbox --disable-gpu --window-size=1000,1000 "$@" 2>/dev/null; }
for page in part.html again.html "part.html#clip=0.5&axis=0"; do
  status=$(chrome --dump-dom "file://$dir/$page" | grep -o '<div id="status">[^<]*</div>')
  [ "$status" = '<div id="status">ok</div>' ] || { echo "FAIL: $page: $status"; fail=1; }
  chrome --screenshot="$dir/shot.png" "file://$dir/$page" >/dev/null
  /usr/bin/python3 - "$dir/shot.png" "$page" <<'PY' || fail=1
import sys
import matplotlib.image as image
import numpy as np
img = (image.imread(sys.argv[1])[:, :, :3] * 255).round().astype(int)
view = img[270:820, 20:880]  # the canvas, below the summary table
colours = {"hex": (59, 111, 214), "pyramid": (224, 180, 0), "tet": (217, 83, 79)}
seen = []
for name, (r, g, b) in colours.items():
    # the shaded colour keeps the hue: each channel a common fraction of the base one
    k = view[:, :, 0] / max(r, 1)
    near = (np.abs(view[:, :, 1] - k * g) < 12) & (np.abs(view[:, :, 2] - k * b) < 12) & (k > 0.4) & (k <= 1.01)
    if near.sum() > 200:
        seen.append(name)
if len(seen) < 2:
    print(f"FAIL: {sys.argv[2]}: the 3D view shows {seen or 'no cell colour'}")
    sys.exit(1)
print(f"{sys.argv[2]}: {', '.join(seen)} in the 3D view")
PY
done
printf '{"not": "a report"}' > "$dir/bad.json"
"$HEXGAP" report -q "$dir/bad.json" -o "$dir/bad.html" 2>/dev/null; rc=$?
[ "$rc" -eq 2 ] && [ ! -e "$dir/bad.html" ] || { echo "FAIL: a bad report gave exit $rc or a page"; fail=1; }
exit $fail
