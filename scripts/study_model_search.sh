#!/usr/bin/env bash
# The study model's random search (issue 16): one study of draws (default
# config/studies/study_model_search.yaml) run by pds_sweep on both study drops with the same
# draws, then the draws that give the study's outcome, ranked (scripts/study_model_candidates.py).
# Usage: scripts/study_model_search.sh OUT_DIR [STUDY [P3D5_MODEL P3D3_MODEL]]
#   (uses an already built pds_sweep; the models default to config/p3d5_study.yaml and
#   config/p3d3_study.yaml)
#   OUT_DIR/p3d5_study/, OUT_DIR/p3d3_study/: the sweeps; OUT_DIR/candidates.csv and the summary
#   printed: how many draws settle low/high, how many of those by the study's path, how many of
#   those settle (P3D3's alpha still within 2 deg over the last 10 s).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
usage="usage: scripts/study_model_search.sh OUT_DIR [STUDY [P3D5_MODEL P3D3_MODEL]]"
[ $# -eq 1 ] || [ $# -eq 2 ] || [ $# -eq 4 ] || { echo "$usage" >&2; exit 2; }
out=$1
study=${2:-$root/config/studies/study_model_search.yaml}
declare -A model=([p3d5_study]=${3:-$root/config/p3d5_study.yaml} [p3d3_study]=${4:-$root/config/p3d3_study.yaml})
[ -x "$bin/pds_sweep" ] || { echo "study_model_search.sh: $bin/pds_sweep is missing: run scripts/build.sh first" >&2; exit 1; }
mkdir -p "$out"
for drop in p3d5_study p3d3_study; do
  echo "[pds] sweeping $drop ($study)"
  "$bin/pds_sweep" --model "${model[$drop]}" --study "$study" --out "$out/$drop" > "$out/$drop.log" 2>&1 \
    || { tail -5 "$out/$drop.log" >&2; exit 1; }
done
/usr/bin/python3 "$here/study_model_candidates.py" "$out/p3d5_study" "$out/p3d3_study" --out "$out/candidates.csv"
