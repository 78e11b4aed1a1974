# Trim map: initial vehicle pitch against the start of stage 2 (the study: "changes in the staging
# times ... can help indicate what staging periods produce the most stable flight"). Starts before
# stage 1 has finished inflating (3.09 s) or so late that stage 2 would still inflate when stage 3
# starts (8.86 s) are recorded as invalid runs, with the reason.
#   rosrun pds pds_sweep --model config/v132.yaml --study config/studies/pitch_vs_stage2.yaml --out output/pitch_vs_stage2
format: pds-study/1
name: pitch_vs_stage2
duration_s: 60
grid:
  initial.pitch_deg: {from: -12, to: 8, steps: 21}
  staging.stages[1].start_s: {from: 3.0, to: 6.5, steps: 8}
