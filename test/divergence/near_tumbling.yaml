# The P3D5-like drop, 30 s, with the near-tumbling table (near_tumbling_aero.yaml): flies, but
# diverges once CM@100deg is raised past about 3.
format: pds-scenario/1
base: ../../config/p3d5_like.yaml
name: near_tumbling
duration_s: 30.0
aero:
  table: near_tumbling_aero.yaml
