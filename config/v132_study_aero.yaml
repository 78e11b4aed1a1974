# The study model's one table (config/v132_study.yaml): v132_aero.yaml's prior with C_M at 50 deg
# raised from -0.02 to -0.005, which moves the table's stable high trim from 47.96 deg to 49.66 deg
# (Cm_conf = 0; the low trim 9.08 deg and the unstable one 30.96 deg do not move), where the study's
# P3D3 settled ("near 49-50 deg"). Scanned with the rest of the study model held (doc/study_model.md):
# C_M@50 = -0.02, -0.01, 0, +0.01, +0.02 put P3D3 at 47.96, 48.93, 50.02, 50.31, 50.58 deg; P3D5 stays
# at 8.99 deg throughout.
format: pds-aero-table/1
name: V-132 study model (the prior, C_M at 50 deg raised by 0.015)
out_of_range: hold
CL:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [-0.30, 0.00, 0.30, 0.52, 0.78, 0.86, 0.85, 0.66, 0.50, 0.48, 0.45, 0.00]
CD:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [0.60, 0.25, 0.12, 0.17, 0.27, 0.36, 0.45, 0.62, 0.74, 0.82, 1.00, 1.10]
CM:
  alpha_deg: [-20, -10, 0, 10, 20, 30, 40, 50, 60, 80, 100]
  values:    [0.10, 0.05, 0.00, -0.01, -0.06, -0.14, -0.18, -0.005, -0.08, -0.08, -0.05]
