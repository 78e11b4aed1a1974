# A scale of zero (residuals are divided by it).
scales:
  Vz: 0.0
