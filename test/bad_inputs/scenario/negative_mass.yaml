# A negative vehicle mass.
base: ../../../config/v132.yaml
vehicle:
  mass_kg: -7250.0
