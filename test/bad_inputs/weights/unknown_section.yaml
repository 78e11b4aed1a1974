# A section other than weights and scales.
weights:
  Vz: 2.0
weight:
  Vh: 2.0
