# Both a grid and a Monte Carlo section.
format: pds-study/1
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
monte_carlo:
  samples: 4
  seed: 1
  parameters:
    initial.roll_deg: {distribution: normal, mean: 0, sigma: 2}
