# The canopy is declared smaller than the last stage's area.
base: ../../../config/v132.yaml
parafoil:
  final_area_m2: 400.0
