# A vehicle of 1e30 kg.
base: ../../../config/v132.yaml
vehicle:
  mass_kg: 1.0e30
