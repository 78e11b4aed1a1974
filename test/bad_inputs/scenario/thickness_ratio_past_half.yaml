# A canopy section thicker than half its chord (Lissaman & Brown's t*, for the apparent-mass tensor).
base: ../../../config/v132.yaml
parafoil:
  apparent_mass_tensor: true
  thickness_ratio: 0.9
