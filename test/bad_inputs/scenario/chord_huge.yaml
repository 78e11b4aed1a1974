# A chord of 1e300 m.
base: ../../../config/v132.yaml
parafoil:
  chord_m: 1.0e300
