#!/usr/bin/env bash
# The main job on the flights bundled in data/synthetic (made by pds_sim with an effect hidden in
# them; the truth is kept aside in data/synthetic/*truth*.yaml): installs what is missing, builds,
# then compares the model with the flights, diagnoses the missing effects in rounds, adds what it found
# and compares again (scripts/diagnose_flights.sh), printing the error before and after and where the
# reports are.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
"$here/install_deps.sh"
"$here/build.sh"
out=${PDS_OUT:-$root/output/main}
model=$root/config/v132.yaml
flights=(--flight "$root/data/synthetic/p3d5_like_flight" --flight "$root/data/synthetic/p3d3_like_flight")
mkdir -p "$out"
echo "[pds] simulating the default V-132 drop"
"$bin/pds_sim" --model "$model" --out "$out/sim"
"$here/diagnose_flights.sh" --model "$model" "${flights[@]}" --out "$out"
