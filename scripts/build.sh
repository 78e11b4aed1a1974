#!/usr/bin/env bash
# Configures and builds the pds catkin package into build/ (standalone catkin build).
# Usage: scripts/build.sh [extra cmake args]   env: PDS_BUILD_DIR (default build), PDS_JOBS
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PDS_BUILD_DIR:-$root/build}
jobs=${PDS_JOBS:-$(nproc)}
# The python3 on PATH may be a pyenv build without the ROS modules: catkin needs Debian's.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 "$@" > "$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target all ${PDS_BUILD_TESTS:+tests}
