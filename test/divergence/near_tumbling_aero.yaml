# A fault-test aero table on the edge of tumbling: the prior with a strong nose-up C_M at 60 and
# 80 deg, so the canopy flies near 96 deg, beyond the last breakpoint. How it ends then hangs on
# CM@100deg: up to about 2 it trims (at 94-130 deg); from about 3 Cm_conf has no zero left and the
# canopy tumbles, so the simulator stops the run (test/divergence/sweep_cm100.yaml shows both).
format: pds-aero-table/1
name: near-tumbling (fault test)
out_of_range: hold
CL:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [-0.30, 0.00, 0.30, 0.52, 0.78, 0.86, 0.85, 0.66, 0.50, 0.48, 0.45, 0.00]
CD:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [0.60, 0.25, 0.12, 0.17, 0.27, 0.36, 0.45, 0.62, 0.74, 0.82, 1.00, 1.10]
CM:
  alpha_deg: [-20, -10, 0, 10, 20, 30, 40, 50, 60, 80, 100]
  values:    [0.10, 0.05, 0.00, -0.01, -0.06, -0.14, -0.18, -0.02, 5.0, 5.0, -0.05]
