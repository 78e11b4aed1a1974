# Monte Carlo over the deployment's initial conditions, the stage-2 start and the stage-1 lift (a
# factor on C_L in stage 1, median 1): the probability of the low trim and the load distribution.
#   rosrun pds pds_sweep --model config/v132.yaml --study config/studies/monte_carlo.yaml --out output/monte_carlo
format: pds-study/1
name: monte_carlo
duration_s: 60
monte_carlo:
  samples: 400
  seed: 20001
  parameters:
    initial.pitch_deg: {distribution: normal, mean: 2.5, sigma: 5}
    initial.roll_deg: {distribution: normal, mean: 0, sigma: 3}
    initial.horizontal_speed_mps: {distribution: uniform, low: 4, high: 12}
    staging.stages[1].start_s: {distribution: uniform, low: 3.5, high: 5.0}
    effects.stage_lift_loss.factor: {distribution: lognormal, mu: 0, sigma: 0.1}   # median 1, about +-10 %
