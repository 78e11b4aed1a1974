# A grid with 2.5 steps.
format: pds-study/1
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 2.5}
