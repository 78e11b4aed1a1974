# A typo in a vehicle key.
base: ../../../config/v132.yaml
vehicle:
  mas_kg: 7250.0
