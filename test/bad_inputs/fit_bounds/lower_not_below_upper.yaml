# Bounds the wrong way round.
format: pds-fit-bounds/1
coefficients:
  CL@10deg: {lower: 1.0, upper: 0.6}
