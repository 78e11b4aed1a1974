# A word where the initial altitude belongs.
base: ../../../config/v132.yaml
initial:
  alt_m: high
