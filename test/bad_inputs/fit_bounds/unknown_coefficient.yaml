# A table entry that does not exist (C_L has no breakpoint at 11 deg).
format: pds-fit-bounds/1
coefficients:
  CL@11deg: {lower: 0.6, upper: 1.0}
