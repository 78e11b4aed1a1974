#!/usr/bin/env bash
# The gtest suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer:
# installs what is missing, builds with -DPDS_SANITIZE=ON into its own build dir and runs every
# gtest through CTest; any sanitizer report fails its test. With PDS_SANITIZE_ROSTESTS=1 the
# rostests run too (real nodes built with the sanitizers).
# env: PDS_ASAN_BUILD_DIR (default build_asan), PDS_JOBS, PDS_TEST_JOBS, PDS_TEST_TIMEOUT_S
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
export PDS_BUILD_DIR=${PDS_ASAN_BUILD_DIR:-$root/build_asan}
source "$here/env.sh"
"$here/install_deps.sh"
PDS_BUILD_TESTS=1 "$here/build.sh" -DPDS_SANITIZE=ON
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
exclude=()
[ "${PDS_SANITIZE_ROSTESTS:-0}" = 1 ] || exclude=(-E rostest)
# Sanitized code runs several times slower: a longer timeout than run_tests.sh's.
ctest --test-dir "$build" --output-on-failure --timeout "${PDS_TEST_TIMEOUT_S:-2700}" \
  -j "${PDS_TEST_JOBS:-2}" "${exclude[@]}"
