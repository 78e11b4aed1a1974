# A study format version that does not exist.
format: pds-study/2
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
