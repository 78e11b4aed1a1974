# Damping for the lines' stretch on rigid lines (no lines.stiffness_n_per_m).
base: ../../../config/v132.yaml
lines:
  damping_ns_per_m: 5000
