#!/usr/bin/env bash
# The diagnosis' null calibration (issue 15, sections 2-3): pds_diagnose (round 1, uncalibrated) on the
# foreign model's null pairs (test/foreign/null_calibration.yaml: no effect, other seeds, pitches and
# stagings than any bench case) in the segmented domain and in the trajectory domain (the second view
# the default verdict combines with), collected into the calibration pds_diagnose ships with. About
# 6 min on 2 cores.
# Usage: scripts/run_null_calibration.sh [OUT_YAML] [WORK_DIR]
#   (defaults: config/diagnosis_null_calibration.yaml, BUILD/null_calibration)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PDS_BUILD_DIR:-$root/build}
out_yaml=${1:-$root/config/diagnosis_null_calibration.yaml}
work=${2:-$build/null_calibration}
FOREIGN_BENCH_MANIFEST=$root/test/foreign/null_calibration.yaml FOREIGN_BENCH_DOMAINS="segmented trajectory" \
  FOREIGN_BENCH_ARGS="--max-rounds 1 --calibration none --witness none" FOREIGN_BENCH_NO_COMPARE=1 \
  "$root/scripts/run_foreign_bench.sh" "$work"
/usr/bin/python3 "$root/scripts/make_null_calibration.py" "$out_yaml" "$work"/segmented/null_*/diagnosis.json \
  --second-view "$work"/trajectory/null_*/diagnosis.json
echo "run_null_calibration: wrote $out_yaml"
