# Bounds of the aero fit (pds_fit --bounds): every table entry within 30% of its prior (at least
# -+0.05), and the lift and drag near the two trims within explicit limits. Entries at alpha no
# flight visits are flagged and left at their prior whatever their bounds.
format: pds-fit-bounds/1
default: {relative: 0.3, absolute_min: 0.05}
coefficients:
  CL@10deg: {lower: 0.6, upper: 1.0}
  CD@10deg: {lower: 0.18, upper: 0.40}
  CL@50deg: {lower: 0.30, upper: 0.65}
  CD@50deg: {lower: 0.60, upper: 1.05}
