#!/usr/bin/env bash
# Sweep throughput (a benchmark, not a test): drops per second of the default scenario (120 s,
# 50 Hz) on 1 and 2 threads, and under MPI on 1 and 2 ranks of one thread each, with the 2-rank to
# 1-rank ratio. Uses an already built pds_sweep (scripts/build.sh). Each figure is the best of
# PDS_BENCH_REPEAT (default 3) runs of bench/sweep_bench.yaml (200 drops). Wall-clock rates need
# an otherwise idle machine; the drops per CPU-second of the 1-thread run do not (they bound what
# N idle cores can do: N times that).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
exe=$bin/pds_sweep
[ -x "$exe" ] || { echo "bench_sweep.sh: $exe is missing: run scripts/build.sh first" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
repeat=${PDS_BENCH_REPEAT:-3}

# Prints the best "wall-rate cpu-rate" (runs/s, runs per CPU-second of rank 0) of `repeat` runs of
# the given launcher prefix and pds_sweep options.
best_rate() {
  local prefix=$1; shift
  local best=0 best_cpu=0 line
  for _ in $(seq "$repeat"); do
    line=$($prefix "$exe" --model "$root/config/v132.yaml" --study "$root/bench/sweep_bench.yaml" \
      --out "$out/run" --no-plots --fresh --quiet "$@" | grep '^ran ')
    read -r best best_cpu < <(echo "$line" | awk -v b="$best" -v bc="$best_cpu" '{
      n = $2; wall = $5; cpu = $(NF-3); r = n / wall; rc = n / cpu
      print (r > b ? r : b), (rc > bc ? rc : bc) }')
  done
  echo "$best $best_cpu"
}

read -r t1 c1 < <(best_rate "" --threads 1)
read -r t2 c2 < <(best_rate "" --threads 2)
printf 'threads: 1 -> %.1f drops/s, 2 -> %.1f drops/s (goal on 2 cores: 200); %.1f drops per CPU-second\n' \
  "$t1" "$t2" "$c1"
if command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  read -r m1 _ < <(best_rate "mpirun -np 1" --threads 1)
  read -r m2 _ < <(best_rate "mpirun -np 2" --threads 1)
  printf 'MPI (1 thread per rank): 1 rank -> %.1f drops/s, 2 ranks -> %.1f drops/s, ratio %.2f\n' \
    "$m1" "$m2" "$(awk -v a="$m1" -v b="$m2" 'BEGIN { print b / a }')"
else
  echo "MPI: mpirun not found (Debian: openmpi-bin)"
fi
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
