# A parameter name with a typo.
format: pds-study/1
grid:
  initial.pich_deg: {from: -5, to: 5, steps: 3}
