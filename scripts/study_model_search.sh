#!/usr/bin/env bash
# The study model's random search (issue 16): one study of draws (default
# config/studies/study_model_search.yaml) run by pds_sweep on both study drops with the same
# draws, then the draws that give the study's outcome, ranked (scripts/study_model_candidates.py).
# Usage: scripts/study_model_search.sh OUT_DIR [STUDY]      (uses an already built pds_sweep)
#   OUT_DIR/p3d5_study/, OUT_DIR/p3d3_study/: the sweeps; OUT_DIR/candidates.csv and the summary
#   printed: how many draws settle low/high, how many of those by the study's path.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
[ $# -ge 1 ] || { echo "usage: scripts/study_model_search.sh OUT_DIR [STUDY]" >&2; exit 2; }
out=$1
study=${2:-$root/config/studies/study_model_search.yaml}
[ -x "$bin/pds_sweep" ] || { echo "study_model_search.sh: $bin/pds_sweep is missing: run scripts/build.sh first" >&2; exit 1; }
mkdir -p "$out"
for drop in p3d5_study p3d3_study; do
  echo "[pds] sweeping $drop ($study)"
  "$bin/pds_sweep" --model "$root/config/$drop.yaml" --study "$study" --out "$out/$drop" > "$out/$drop.log" 2>&1 \
    || { tail -5 "$out/$drop.log" >&2; exit 1; }
done
/usr/bin/python3 "$here/study_model_candidates.py" "$out/p3d5_study" "$out/p3d3_study" --out "$out/candidates.csv"
