# A negative weight.
weights:
  Vz: -1.0
