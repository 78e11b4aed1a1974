# Broken on purpose: the aero table's C_D breakpoints are not in order.
format: pds-scenario/1
base: ../../../config/p3d5_like.yaml
name: unordered_table
aero:
  table: unordered_aero.yaml
