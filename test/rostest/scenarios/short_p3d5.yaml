# p3d5_like cut to the first 30 s: every stage fires and inflates (the last by 23.9 s).
format: pds-scenario/1
base: ../../../config/p3d5_like.yaml
name: short_p3d5
duration_s: 30.0
