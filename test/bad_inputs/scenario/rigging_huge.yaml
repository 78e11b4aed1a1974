# A rigging angle of 1e6 deg.
base: ../../../config/v132.yaml
parafoil:
  rigging_angle_deg: 1.0e6
