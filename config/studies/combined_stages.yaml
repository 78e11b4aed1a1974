# Stages 1 and 2 combined (17 cells open in stage 1 instead of 11) against separate stages, over a
# range of initial pitch: trim and peak loads (the study: "the greater loads produced by these
# larger areas must be examined to ensure the safety of the vehicle").
#   rosrun pds pds_sweep --model config/v132.yaml --study config/studies/combined_stages.yaml --out output/combined_stages
format: pds-study/1
name: combined_stages
duration_s: 60
grid:
  initial.pitch_deg: {from: -12, to: 12, steps: 13}
compare_combined: [1]
