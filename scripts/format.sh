#!/usr/bin/env bash
# Formats every C++ file of the repository (tracked or new, not ignored) with .clang-format (clang-format 14, Debian's).
#   scripts/format.sh           # rewrite in place
#   scripts/format.sh --check   # list the files that differ; exit 1 if any
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
fmt=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$fmt" ] || { echo "format: clang-format-14 is not installed (scripts/install-deps.sh)" >&2; exit 1; }
# Tracked files and new ones not ignored (a file not yet added is checked too).
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.h' '*.cc' '*.hpp')
if [ "${1:-}" = --check ]; then
  bad=()
  for f in "${files[@]}"; do
    "$fmt" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done
  if [ ${#bad[@]} -gt 0 ]; then
    printf 'format: not formatted by .clang-format: %s\n' "${bad[@]}" >&2
    echo "format: run scripts/format.sh" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files follow .clang-format"
else
  "$fmt" -i "${files[@]}"
fi
