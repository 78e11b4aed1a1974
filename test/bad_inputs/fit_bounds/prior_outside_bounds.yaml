# Bounds that exclude the prior value 0.78.
format: pds-fit-bounds/1
coefficients:
  CL@10deg: {lower: 0.9, upper: 1.2}
