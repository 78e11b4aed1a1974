#!/usr/bin/env bash
# README's figure of the elastic lines and the vehicle's roll (issue 16): pds_sim on the default
# drop (config/v132.yaml) with rigid lines and with elastic ones of two stiffnesses, and on P3D5's
# config (config/p3d5_like.yaml) with the weathercock and line twist pds_yaw_fit found for it, the
# vehicle's roll locked and freed; then the line tension, the stretch and the relative roll.
# Usage: scripts/make_lines_figure.sh [OUT_PNG]     (default: doc/figures/lines_and_roll.png)
#   env: PDS_BUILD_DIR (default build). About 5 s.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/figure_env.sh"
out_png=${1:-$root/doc/figures/lines_and_roll.png}
# Damping 10 % of critical for a 600 kg canopy on the lines' spring.
printf 'format: pds-scenario/1\nlines: {stiffness_n_per_m: 1.0e6, damping_ns_per_m: 4899}\n' > "$work/k1e6.yaml"
printf 'format: pds-scenario/1\nlines: {stiffness_n_per_m: 2.0e5, damping_ns_per_m: 2191}\n' > "$work/k2e5.yaml"
# P3D5's fitted weathercock and twist (doc/fitting.md, pds_yaw_fit on the shared records).
swing='vehicle: {yaw_moment_m3_per_rad: 32.5, yaw_damping_m4: 259}\ninitial: {rel_yaw_deg: 68, rel_yaw_rate_dps: 11}\n'
printf "format: pds-scenario/1\n$swing" > "$work/locked.yaml"
printf "format: pds-scenario/1\n${swing}joint: {vehicle_roll: true, roll_stiffness_nm_per_rad: 2.0e5, roll_damping_nms_per_rad: 4.0e4}\n" > "$work/roll2e5.yaml"
printf "format: pds-scenario/1\n${swing}joint: {vehicle_roll: true, roll_stiffness_nm_per_rad: 0, roll_damping_nms_per_rad: 4.0e4}\n" > "$work/roll0.yaml"
"$sim" --model "$root/config/v132.yaml" --out "$work" --name "v132__rigid" > /dev/null
for lines in k1e6 k2e5; do
  "$sim" --model "$root/config/v132.yaml" --overlay "$work/$lines.yaml" --out "$work" --name "v132__$lines" > /dev/null
done
for roll in locked roll2e5 roll0; do
  "$sim" --model "$root/config/p3d5_like.yaml" --overlay "$work/$roll.yaml" --out "$work" --name "p3d5__$roll" > /dev/null
done
mkdir -p "$(dirname "$out_png")"
/usr/bin/python3 "$root/scripts/plot_lines_and_roll.py" "$work" "$out_png"
echo "make_lines_figure: wrote $out_png"
