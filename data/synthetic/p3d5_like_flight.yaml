# simulated by pds_sim from /work/main/config/p3d5_like.yaml
# synthetic flight with sensor noise; the truth is in p3d5_like_flight_truth.yaml

format: pds-drop-record/1
name: "p3d5_like"
description: "simulated by pds_sim from scenario /work/main/config/p3d5_like.yaml"
release_time_s: 104
gravity_mps2: 9.80665
vehicle:
  mass_kg: 7250
  inertia_kgm2: [9500, 42000, 45000]
  drag_area_m2: 14
  confluence_to_cg_m: 3.2
parafoil:
  mass_kg: 300
  final_area_m2: 508
  span_m: 43.05
  chord_m: 11.8
  line_length_m: 28
  rigging_angle_deg: 9.6
  hanging_angle_deg: 5
stages:
  - {start_s: 104, area_m2: 91.4, inflate_s: 3.09}
  - {start_s: 108.11, area_m2: 177.8, inflate_s: 2.61}
  - {start_s: 112.86, area_m2: 279.4, inflate_s: 3.03}
  - {start_s: 119.22, area_m2: 396.2, inflate_s: 3.16}
  - {start_s: 124.77, area_m2: 508, inflate_s: 3.12}
atmosphere:
  model: us1976
