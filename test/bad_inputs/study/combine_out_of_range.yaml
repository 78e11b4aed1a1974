# compare_combined names a stage the scenario does not have.
format: pds-study/1
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
compare_combined: [7]
