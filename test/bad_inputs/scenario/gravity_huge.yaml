# Gravity of 1e10 m/s^2.
base: ../../../config/v132.yaml
gravity_mps2: 1.0e10
