#!/usr/bin/env bash
# Remakes data/synthetic/: two flights (P3D5-like, low trim; P3D3-like, high trim: the variant that
# gets there without an effect) simulated with the effect of data/synthetic/truth_overlay.yaml
# hidden in them and sensor noise on, in the
# drop-record format; each flight's truth sits beside it in NAME_truth.yaml.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/env.sh"
out=$root/data/synthetic
for scenario in p3d5_like p3d3_like_pitch; do
  v=${scenario%_pitch}
  # The bundled files are this script's own: pds_sim replaces only files it listed itself.
  rm -f "$out/${v}_flight.csv" "$out/${v}_flight.yaml" "$out/${v}_flight_truth.yaml"
  "$bin/pds_sim" --model "$root/config/$scenario.yaml" --overlay "$out/truth_overlay.yaml" --out "$out" --name "${v}_flight" \
    --noise-seed 2026 > /dev/null
  rm -f "$out/${v}_flight_parafoil.csv" "$out/${v}_flight_summary.json" "$out/.${v}_flight.pds-output"
done
echo "[pds] wrote $out"
