# V-132 deployment aero prior: the study's step functions (values at alpha breakpoints, linear
# between them) for C_L, C_D and C_M about the quarter chord, against parafoil alpha.
# 12 + 12 + 11 = 35 coefficients, the number the study's optimizer changed.
# Shaped after the study's Figures 6-8: a lift peak near 15 deg, drag that keeps rising into the
# deployment's high-alpha range, and a Cm_conf with three zero crossings (stable near 9 deg,
# unstable near 31 deg, stable near 48 deg) for the V-132 geometry (R/c = 28/11.8, rigging 9.6).
# Values are a documented engineering prior, not NASA data.
format: pds-aero-table/1
name: V-132 deployment prior
out_of_range: hold
CL:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [-0.30, 0.00, 0.30, 0.52, 0.78, 0.86, 0.85, 0.66, 0.50, 0.48, 0.45, 0.00]
CD:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [0.60, 0.25, 0.12, 0.17, 0.27, 0.36, 0.45, 0.62, 0.74, 0.82, 1.00, 1.10]
CM:
  alpha_deg: [-20, -10, 0, 10, 20, 30, 40, 50, 60, 80, 100]
  values:    [0.10, 0.05, 0.00, -0.01, -0.06, -0.14, -0.18, -0.02, -0.08, -0.08, -0.05]
