#!/usr/bin/env bash
# Builds and runs the benchmarks (timings live here, never in tests). Args go to every benchmark.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
"$here/install_deps.sh"
"$here/build.sh"
cmake --build "$build" --target benchmarks -j "${PDS_JOBS:-$(nproc)}"
for b in "$build"/bench/bench_*; do
  echo "== $(basename "$b")"
  "$b" "$@"
done
