#!/usr/bin/env bash
# The main job on the flights bundled in data/synthetic (made by pds_sim with an effect hidden in
# them; the truth is kept aside in data/synthetic/*truth*.yaml): installs what is missing, builds,
# then compares the model with the flights, diagnoses the missing effects in rounds, adds what it found
# and compares again, printing the error before and after and where the reports are.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
"$here/install_deps.sh"
"$here/build.sh"
out=${PDS_OUT:-$root/output/main}
model=$root/config/v132.yaml
flights=(--flight "$root/data/synthetic/p3d5_like_flight" --flight "$root/data/synthetic/p3d3_like_flight")
mkdir -p "$out"
echo "[pds] 1/4 simulating the default V-132 drop"
"$bin/pds_sim" --model "$model" --out "$out/sim"
echo "[pds] 2/4 comparing the model with the bundled flights"
"$bin/pds_compare" --model "$model" "${flights[@]}" --out "$out/compare_before"
echo "[pds] 3/4 diagnosing the missing effects (in rounds)"
"$bin/pds_diagnose" --model "$model" "${flights[@]}" --out "$out/diagnosis"
if [ ! -f "$out/diagnosis/overlay.yaml" ]; then
  echo "[pds] no effect found: see $out/diagnosis/report.html"
  exit 0
fi
echo "[pds] 4/4 adding what was found and comparing again"
"$bin/pds_compare" --model "$model" --overlay "$out/diagnosis/overlay.yaml" "${flights[@]}" --out "$out/compare_after"
/usr/bin/python3 "$here/print_error_fall.py" "$out/compare_after/comparison.json" "$out/diagnosis/diagnosis.json"
cat <<MSG
[pds] reports:
  model against flights, before:          $out/compare_before/report.html
  diagnosis (rounds, rankings):           $out/diagnosis/report.html
  before and after adding what it found:  $out/compare_after/report.html
  what it found, as a scenario overlay:   $out/diagnosis/overlay.yaml
MSG
