# 16 Monte Carlo samples for the resume test: the draws as well as the runs must come out the same.
format: pds-study/1
name: mc_small
duration_s: 20
monte_carlo:
  samples: 16
  seed: 99
  parameters:
    initial.pitch_deg: {distribution: normal, mean: 0, sigma: 6}
    initial.horizontal_speed_mps: {distribution: uniform, low: 4, high: 12}
