# 1e-400: too small for a double, not a word.
base: ../../../config/v132.yaml
initial:
  pitch_deg: 1e-400
