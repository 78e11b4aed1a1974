#!/usr/bin/env bash
# Sweep throughput (a benchmark, not a test): drops per second of the default scenario (120 s,
# 50 Hz) on 1 and 2 threads, and under MPI on 1 and 2 ranks of one thread each, with the 2-rank to
# 1-rank ratio. Uses an already built pds_sweep (scripts/build.sh). Each figure is the best of
# PDS_BENCH_REPEAT (default 3) runs of bench/sweep_bench.yaml (200 drops).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
exe=$bin/pds_sweep
[ -x "$exe" ] || { echo "bench_sweep.sh: $exe is missing: run scripts/build.sh first" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
repeat=${PDS_BENCH_REPEAT:-3}

# Prints the best runs/s of `repeat` runs of the given launcher prefix and pds_sweep options.
best_rate() {
  local prefix=$1; shift
  local best=0 rate
  for _ in $(seq "$repeat"); do
    rate=$($prefix "$exe" --model "$root/config/v132.yaml" --study "$root/bench/sweep_bench.yaml" \
      --out "$out/run" --no-report --fresh --quiet "$@" | sed -n 's/^ran .* s: \([0-9.]*\) runs\/s.*/\1/p')
    best=$(awk -v a="$best" -v b="$rate" 'BEGIN { print (b > a) ? b : a }')
  done
  echo "$best"
}

t1=$(best_rate "" --threads 1)
t2=$(best_rate "" --threads 2)
echo "threads: 1 -> $t1 drops/s, 2 -> $t2 drops/s (goal on 2 cores: 200)"
if command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  m1=$(best_rate "mpirun -np 1" --threads 1)
  m2=$(best_rate "mpirun -np 2" --threads 1)
  echo "MPI (1 thread per rank): 1 rank -> $m1 drops/s, 2 ranks -> $m2 drops/s," \
    "ratio $(awk -v a="$m1" -v b="$m2" 'BEGIN { printf "%.2f", b / a }')"
else
  echo "MPI: mpirun not found (Debian: openmpi-bin)"
fi
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
