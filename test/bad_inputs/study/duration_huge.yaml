# A duration override of 1e30 s.
format: pds-study/1
duration_s: 1.0e30
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
