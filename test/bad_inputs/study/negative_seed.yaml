# A negative seed.
format: pds-study/1
monte_carlo:
  samples: 4
  seed: -1
  parameters:
    initial.pitch_deg: {distribution: normal, mean: 0, sigma: 6}
