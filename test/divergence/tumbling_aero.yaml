# A deliberately broken aero table for the fault tests: the prior's C_L and C_D with a large
# nose-up C_M at every alpha, so Cm_conf has no zero crossing and the canopy has no trim: it
# pitches up faster and faster once the area grows, until the simulator stops the run.
format: pds-aero-table/1
name: tumbling canopy (fault test)
out_of_range: hold
CL:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [-0.30, 0.00, 0.30, 0.52, 0.78, 0.86, 0.85, 0.66, 0.50, 0.48, 0.45, 0.00]
CD:
  alpha_deg: [-20, -10, 0, 5, 10, 15, 20, 30, 40, 50, 70, 100]
  values:    [0.60, 0.25, 0.12, 0.17, 0.27, 0.36, 0.45, 0.62, 0.74, 0.82, 1.00, 1.10]
CM:
  alpha_deg: [-20, -10, 0, 10, 20, 30, 40, 50, 60, 80, 100]
  values:    [5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0, 5.0]
