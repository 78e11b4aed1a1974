# A word where a weight belongs.
weights:
  Vz: heavy
