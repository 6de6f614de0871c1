#!/usr/bin/env bash
# Progress on stderr (tools/cli/progress_line.h), the built-in part meshed
# in a pseudo-terminal (util-linux `script`): lines rewritten in place with a
# percentage or "running", each wiped before the next stage line, so that
# what a person sees at the end holds no progress text; with -q nothing at
# all; and, stderr in a file, no carriage return or escape code.
#   progress_lines.sh HEXGAP
set -u
HEXGAP="$1"
command -v script >/dev/null || { echo "SKIP: no script(1)"; exit 77; }
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
# Its frame field alone takes over a second: several updates even on a fast machine.
script -qec "'$HEXGAP' mesh --param ff --size 0.4 --tet-size 0.08 -o '$dir/a.mesh'" /dev/null > "$dir/tty.log" 2>&1 || { echo "FAIL: mesh in a terminal"; exit 1; }
/usr/bin/python3 - "$dir/tty.log" <<'PY' || fail=1
import re, sys
text = open(sys.argv[1], "rb").read().decode()
in_place = re.findall(r"\r\[hexgap\] [^\r\n]*?(?:\d+\.\d%|running) +\d+\.\d s\x1b\[K", text)
assert in_place, "no progress line in place: %r" % text[:400]
for line in text.replace("\r\n", "\n").split("\n"):
    seen = line.replace("\x1b[K", "").split("\r")[-1]  # what stays visible on this line
    assert not re.search(r"(\d+\.\d%|running) +\d+\.\d s$", seen), "progress left on screen: %r" % line
print("%d progress updates in place, all wiped" % len(in_place))
PY
script -qec "'$HEXGAP' mesh -q --size 0.2 -o '$dir/b.mesh'" /dev/null > "$dir/quiet.log" 2>&1 || { echo "FAIL: mesh -q"; exit 1; }
[ -s "$dir/quiet.log" ] && { echo "FAIL: -q printed: $(head -c 200 "$dir/quiet.log")"; fail=1; }
"$HEXGAP" mesh --size 0.2 -o "$dir/c.mesh" 2> "$dir/file.log" || { echo "FAIL: mesh, stderr in a file"; exit 1; }
if grep -q $'\r\|\x1b' "$dir/file.log"; then echo "FAIL: terminal codes in a log file"; fail=1; fi
[ $fail -eq 0 ] && echo "progress_lines: 3 passed, 0 failed"
exit $fail
