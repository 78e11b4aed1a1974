# The study's first suggestion: vary the vehicle's initial pitch to find the range of initial pitch
# angles that trims the parafoil at the low angle of attack. Run with:
#   rosrun pds pds_sweep --model config/v132.yaml --study config/studies/pitch_grid.yaml --out output/pitch_grid
format: pds-study/1
name: pitch_grid
description: initial vehicle pitch from -20 to +20 deg, 1 deg apart
duration_s: 60          # the trim has settled well before 60 s; the last 10 s give the settled alpha
grid:
  initial.pitch_deg: {from: -20, to: 20, steps: 41}
