#!/usr/bin/env bash
# The mismatch bench (issue 15, section 1): generates the foreign-model bench (test/foreign/bench.yaml,
# deterministic) and runs pds_diagnose on every case's LOW/HIGH pair, one case at a time, then writes
# the table (case, expected, named, cost before/after per flight, hit rate, false alarms, coverage).
# Usage: scripts/run_foreign_bench.sh [OUT_DIR]        (default: BUILD/foreign_bench)
#   env: PDS_BUILD_DIR (default build), FOREIGN_BENCH_DOMAINS (default "trajectory"; add
#        "equation_error" for --domain equation_error --refit-aero), FOREIGN_BENCH_CASES (ids; default all),
#        FOREIGN_BENCH_KEEP=1 keeps a case's existing diagnosis and comparison instead of running them again,
#        FOREIGN_BENCH_MANIFEST (default test/foreign/bench.yaml), FOREIGN_BENCH_ARGS (more pds_diagnose
#        arguments), FOREIGN_BENCH_REDUCTION_ARGS (reduction choices, e.g. "--parafoil-pitch vehicle_pitch",
#        given to pds_diagnose and pds_compare alike), FOREIGN_BENCH_NO_COMPARE=1 (no pds_compare per
#        case, no table).
# OUT/footprint.tsv: each case's footprint against the model-form error (test/foreign/bench_footprint.hpp).
# Per case: OUT/DOMAIN/CASE/ (pds_diagnose), CASE.leader_overlay.yaml and CASE.compare/ (pds_compare of
# the pair without and with the leader, for the cost per flight), logs beside them.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PDS_BUILD_DIR:-$root/build}
bin=$build/devel/lib/pds
out=${1:-$build/foreign_bench}
domains=${FOREIGN_BENCH_DOMAINS:-trajectory}
for tool in pds_foreign_drop pds_bench_footprint pds_diagnose; do
  [ -x "$bin/$tool" ] || { echo "run_foreign_bench: $bin/$tool not built (build with PDS_BUILD_TESTS=1)" >&2; exit 1; }
done
mkdir -p "$out"
manifest=${FOREIGN_BENCH_MANIFEST:-$root/test/foreign/bench.yaml}
read -r -a extra_args <<< "${FOREIGN_BENCH_ARGS:-}"
read -r -a reduction_args <<< "${FOREIGN_BENCH_REDUCTION_ARGS:-}"
"$bin/pds_foreign_drop" --bench "$manifest" --out "$out/records"
# How far each case's effect moves its records against the model-form error (the table's column).
"$bin/pds_bench_footprint" --bench "$manifest" --model "$root/config/v132.yaml" --work "$out/footprint_records" \
  > "$out/footprint.tsv.tmp" 2> "$out/footprint.log" && mv "$out/footprint.tsv.tmp" "$out/footprint.tsv" \
  || { echo "run_foreign_bench: pds_bench_footprint failed, see $out/footprint.log" >&2; exit 1; }
for domain in $domains; do
  mkdir -p "$out/$domain"
  while IFS=$'\t' read -r id expect low high low_alpha high_alpha comparable; do
    [ "$id" = case ] && continue
    if [ -n "${FOREIGN_BENCH_CASES:-}" ] && ! [[ " $FOREIGN_BENCH_CASES " == *" $id "* ]]; then continue; fi
    dir=$out/$domain/$id
    if ! { [ "${FOREIGN_BENCH_KEEP:-0}" = 1 ] && [ -f "$dir/diagnosis.json" ]; }; then
    args=(--model "$root/config/v132.yaml" --flight "$out/records/$low" --flight "$out/records/$high" --out "$dir" --no-plots)
    [ "$domain" = equation_error ] && args+=(--domain equation_error --refit-aero)
    [ "$domain" = segmented ] && args+=(--domain segmented)
    [ "$domain" = trajectory ] && args+=(--domain trajectory)
    args+=("${extra_args[@]}" "${reduction_args[@]}")
    echo "run_foreign_bench: $domain $id"
    start=$(date +%s)
    if ! "$bin/pds_diagnose" "${args[@]}" > "$dir.log" 2>&1; then
      echo "run_foreign_bench: pds_diagnose failed on $id ($domain), see $dir.log" >&2
    fi
    echo "run_foreign_bench: $domain $id took $(( $(date +%s) - start )) s"
    fi
    # Per flight before/after: pds_compare with everything the rounds found (overlay.yaml), or, when
    # nothing was found, with round 1's leader (significant or not).
    [ "${FOREIGN_BENCH_NO_COMPARE:-0}" = 1 ] && continue
    if [ -f "$dir/diagnosis.json" ] && ! { [ "${FOREIGN_BENCH_KEEP:-0}" = 1 ] && [ -f "$dir.compare/comparison.json" ]; }; then
      overlay=$dir/overlay.yaml
      if [ ! -f "$overlay" ]; then
        overlay=$dir.leader_overlay.yaml
        /usr/bin/python3 "$root/scripts/foreign_bench_table.py" overlay "$dir/diagnosis.json" "$overlay" || overlay=
      fi
      if [ -n "$overlay" ]; then
        "$bin/pds_compare" --model "$root/config/v132.yaml" --flight "$out/records/$low" --flight "$out/records/$high" \
          --overlay "$overlay" "${reduction_args[@]}" --out "$dir.compare" > "$dir.compare.log" 2>&1 \
          || echo "run_foreign_bench: pds_compare failed on $id ($domain), see $dir.compare.log" >&2
      fi
    fi
  done < "$out/records/index.tsv"
done
[ "${FOREIGN_BENCH_NO_COMPARE:-0}" = 1 ] && exit 0
/usr/bin/python3 "$root/scripts/foreign_bench_table.py" table "$out" $domains | tee "$out/table.md"
