#!/usr/bin/env bash
# Every test: installs what is missing, builds the package and its tests, runs gtests and
# rostests through CTest (non-zero exit on any failure).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
"$here/install_deps.sh"
PDS_BUILD_TESTS=1 "$here/build.sh"
ctest --test-dir "$build" --output-on-failure --timeout "${PDS_TEST_TIMEOUT_S:-900}" -j "${PDS_TEST_JOBS:-2}"
