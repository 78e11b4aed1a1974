# A distribution that is not offered.
format: pds-study/1
monte_carlo:
  samples: 4
  seed: 1
  parameters:
    initial.pitch_deg: {distribution: gaussian, mean: 0, sigma: 6}
