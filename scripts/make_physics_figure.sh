#!/usr/bin/env bash
# README's figure of the physics switches (issue 16): pds_sim on the default drop (config/v132.yaml)
# as shipped, with the enclosed air's momentum terms (parafoil.enclosed_air_momentum) and with the
# Lissaman-Brown apparent-mass tensor (parafoil.apparent_mass_tensor), and on the study drops
# (config/p3d5_study.yaml, config/p3d3_study.yaml), which carry both, as shipped, without the
# enclosed air's momentum and without the tensor (effects.apparent_mass.k 0); then the parafoil
# alpha of every run.
# Usage: scripts/make_physics_figure.sh [OUT_PNG]     (default: doc/figures/physics_switches.png)
#   env: PDS_BUILD_DIR (default build). About 10 s.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/figure_env.sh"
out_png=${1:-$root/doc/figures/physics_switches.png}
printf 'format: pds-scenario/1\nparafoil: {enclosed_air_momentum: true}\n' > "$work/v132_enclosed_air.yaml"
printf 'format: pds-scenario/1\nparafoil: {apparent_mass_tensor: true}\n' > "$work/v132_tensor.yaml"
printf 'format: pds-scenario/1\nparafoil: {enclosed_air_momentum: false}\n' > "$work/study_enclosed_air.yaml"
printf 'format: pds-scenario/1\neffects:\n  - {id: apparent_mass, params: {k: 0}}\n' > "$work/study_tensor.yaml"
for scenario in v132 p3d5_study p3d3_study; do
  "$sim" --model "$root/config/$scenario.yaml" --out "$work" --name "${scenario}__shipped" > /dev/null
  kind=study; [ "$scenario" = v132 ] && kind=v132
  for switch in enclosed_air tensor; do
    "$sim" --model "$root/config/$scenario.yaml" --overlay "$work/${kind}_$switch.yaml" \
      --out "$work" --name "${scenario}__$switch" > /dev/null
  done
done
mkdir -p "$(dirname "$out_png")"
/usr/bin/python3 "$root/scripts/plot_physics_switches.py" "$work" "$out_png"
echo "make_physics_figure: wrote $out_png"
