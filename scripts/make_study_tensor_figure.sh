#!/usr/bin/env bash
# README's figure of the study model's apparent-mass scale (issue 16): pds_sweep runs
# config/studies/study_tensor_scale.yaml (the scale k on Lissaman and Brown's tensor, 0 to 1.2) on
# both study drops, and pds_sim flies P3D3 at four scales; then where each drop settles against k,
# and P3D3's parafoil alpha at those four.
# Usage: scripts/make_study_tensor_figure.sh [OUT_PNG]   (default: doc/figures/study_tensor_scale.png)
#   env: PDS_BUILD_DIR (default build). About 40 s on two cores.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/figure_env.sh"
out_png=${1:-$root/doc/figures/study_tensor_scale.png}
for drop in p3d5_study p3d3_study; do
  "$bin/pds_sweep" --model "$root/config/$drop.yaml" --study "$root/config/studies/study_tensor_scale.yaml" \
    --out "$work/$drop" --quiet --no-plots > /dev/null
done
for k in 0 0.35 0.7 1.0; do
  printf 'format: pds-scenario/1\neffects:\n  - {id: apparent_mass, params: {k: %s}}\n' "$k" > "$work/k$k.yaml"
  "$sim" --model "$root/config/p3d3_study.yaml" --overlay "$work/k$k.yaml" --out "$work" \
    --name "p3d3_study__k$k" > /dev/null
done
mkdir -p "$(dirname "$out_png")"
/usr/bin/python3 "$root/scripts/plot_study_tensor_scale.py" "$work" "$out_png"
echo "make_study_tensor_figure: wrote $out_png"
