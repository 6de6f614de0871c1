#!/usr/bin/env bash
# Configures and builds hexgap: scripts/build.sh [BUILD_TYPE [BUILD_DIR]]
# (installs missing Debian packages first).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
type="${1:-RelWithDebInfo}"
dir="${2:-$root/build/$(echo "$type" | tr '[:upper:]' '[:lower:]')}"
"$root/scripts/install-deps.sh"
# Object files cached by path relative to the checkout, and without the
# build folder in the key (ccache hashes it for -g builds), so that a fresh
# clone reuses them; its debug information then names the first checkout.
export CCACHE_BASEDIR="$root"
export CCACHE_NOHASHDIR=1
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" >/dev/null
fi
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --build "$dir" -j "$jobs"
