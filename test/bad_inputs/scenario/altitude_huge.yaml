# A release altitude of 1e308 m.
base: ../../../config/v132.yaml
initial:
  alt_m: 1.0e308
