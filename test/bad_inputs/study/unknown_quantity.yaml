# A recorded quantity that does not exist.
format: pds-study/1
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
record: [settled_alpha, peak_load]
