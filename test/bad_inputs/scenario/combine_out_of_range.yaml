# Combining stage 5 with a sixth that does not exist.
base: ../../../config/v132.yaml
staging:
  combine: [5]
