#!/usr/bin/env bash
# Fuzzes the input readers (fuzz/: drop record, scenario + aero table + effects, bag) with
# libFuzzer under AddressSanitizer and UndefinedBehaviorSanitizer, each for a bounded time.
# Usage: scripts/run_fuzz.sh [seconds_per_target, default 60] [target ...]   (targets: drop_record
# scenario bag; default all)   env: PDS_FUZZ_BUILD_DIR (default build_fuzz), PDS_JOBS,
# PDS_FUZZ_CRASH_DIR (default output/fuzz_crashes), PDS_FUZZ_FLAGS (more libFuzzer flags).
# Exits non-zero when any target crashes; its reproducers are copied to PDS_FUZZ_CRASH_DIR/<target>.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
seconds=${1:-60}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(drop_record scenario bag)
build=${PDS_FUZZ_BUILD_DIR:-$root/build_fuzz}
crash_dir=${PDS_FUZZ_CRASH_DIR:-$root/output/fuzz_crashes}
jobs=${PDS_JOBS:-$(nproc)}
export PDS_BUILD_DIR=$build
source "$here/env.sh"

"$here/install_deps.sh"
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DPDS_FUZZ=ON -DPDS_SANITIZE=ON > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target fuzz_targets pds_record_to_bag_node

# Seeds are rebuilt every run; the corpus each target grows is kept in the build dir.
rm -rf "$build/fuzz_seeds"
/usr/bin/python3 "$here/make_fuzz_seeds.py" "$build/fuzz_seeds" --record-to-bag "$build/devel/lib/pds/pds_record_to_bag"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
failed=()
summary=()
for t in "${targets[@]}"; do
  corpus=$build/fuzz_corpus/$t
  artifacts=$build/fuzz_artifacts/$t
  log=$build/fuzz_logs/$t.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  echo "[pds] fuzzing $t for ${seconds}s (log $log)"
  rc=0
  # shellcheck disable=SC2086
  "$build/fuzz/fuzz_$t" "$corpus" "$build/fuzz_seeds/$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$artifacts/" -print_final_stats=1 ${PDS_FUZZ_FLAGS:-} \
    > "$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9A-Za-z]*\).*/\1/p' <<<"$last")
  line="$t: ${execs:-?} execs in ${seconds}s, cov ${cov:-?}, ft ${ft:-?}, corpus ${corp:-?} (units/size)"
  crashes=$(find "$artifacts" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$crashes" -gt 0 ]; then
    mkdir -p "$crash_dir/$t"
    find "$artifacts" -type f -exec cp {} "$crash_dir/$t/" \;
    cp "$log" "$crash_dir/$t/"
    line+=", FAILED (exit $rc, $crashes artifacts, copied to $crash_dir/$t)"
    failed+=("$t")
    grep -E 'ERROR:|SUMMARY:|terminate called|what\(\)' "$log" | head -5 || true
  fi
  echo "[pds] $line"
  summary+=("$line")
done
echo "[pds] fuzz summary:"
printf '  %s\n' "${summary[@]}"
if [ ${#failed[@]} -gt 0 ]; then
  echo "[pds] fuzzing found crashes in: ${failed[*]} (reproduce: $build/fuzz/fuzz_TARGET FILE)" >&2
  exit 1
fi
