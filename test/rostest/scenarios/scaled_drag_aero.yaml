# The V-132 prior with every C_D value 1.1 times larger: a second table for the reload test.
format: pds-aero-table/1
name: V-132 prior with drag x1.1
out_of_range: hold
CL:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [-0.30, 0.00, 0.30, 0.52, 0.78, 0.86, 0.85, 0.66, 0.50, 0.48, 0.45, 0.00]
CD:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [0.660, 0.275, 0.132, 0.187, 0.297, 0.396, 0.495, 0.682, 0.814, 0.902, 1.100, 1.210]
CM:
  alpha_deg: [-20, -10, 0, 10, 20, 30, 40, 50, 60, 80, 100]
  values:    [0.10, 0.05, 0.00, -0.01, -0.06, -0.14, -0.18, -0.02, -0.08, -0.08, -0.05]
