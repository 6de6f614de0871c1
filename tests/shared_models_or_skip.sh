# Sourced by the shared group's scripts: `shared_models_or_skip DIR` returns
# when DIR holds the shared models; otherwise it fails the test under CI
# (HEXGAP_REQUIRE_SHARED=1) and skips it (exit 77, ctest's SKIP_RETURN_CODE)
# elsewhere.
shared_models_or_skip() {
  [ -f "$1/README.md" ] && return 0
  if [ "${HEXGAP_REQUIRE_SHARED:-0}" = 1 ]; then echo "FAIL: $1 missing"; exit 1; fi
  echo "skipped: $1 not found"; exit 77
}
