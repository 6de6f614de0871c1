#!/usr/bin/env bash
# Proves that a change kept the pipeline's behaviour: meshes the built-in part
# and the shared models of scripts/results.sh with two builds (Release) and
# compares the hashes of their sorted cells (scripts/cells_hash.py).
#   scripts/same_cells.sh OLD_HEXGAP NEW_HEXGAP [SHARED_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
old="$1" new="$2" shared="${3:-$root/../shared/data}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
inputs=("" "$shared/models/hexme_s07c_notch.vtk" "$shared/models/fandisk.off" "$shared/models/bunny.off")
status=0
for input in "${inputs[@]}"; do
  name=$(basename "${input:-builtin}"); name="${name%.*}"
  for which in old new; do
    bin="$old"; [ "$which" = new ] && bin="$new"
    # shellcheck disable=SC2086
    "$bin" mesh -q $input -o "$work/$name.$which.mesh"
  done
  a=$(/usr/bin/python3 "$root/scripts/cells_hash.py" "$work/$name.old.mesh" | cut -d' ' -f1)
  b=$(/usr/bin/python3 "$root/scripts/cells_hash.py" "$work/$name.new.mesh" | cut -d' ' -f1)
  if [ "$a" = "$b" ]; then echo "same cells: $name ($a)"; else echo "DIFFERENT cells: $name ($a against $b)"; status=1; fi
done
exit $status
