# The initial velocity with two components.
base: ../../../config/v132.yaml
initial:
  vel_ned_mps: [3.95, 6.22]
