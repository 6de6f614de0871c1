#!/usr/bin/env bash
# Installs what is missing, builds (RelWithDebInfo) and runs the whole CTest
# suite. Tests labelled "shared" need ../shared/data/models: they are skipped
# when it is absent, unless HEXGAP_REQUIRE_SHARED=1 (set by .ci/run).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="$root/build/relwithdebinfo"
"$root/scripts/build.sh" RelWithDebInfo "$dir"
jobs="$(nproc 2>/dev/null || echo 2)"
cd "$dir"
ctest --output-on-failure -j "$jobs" "$@"
