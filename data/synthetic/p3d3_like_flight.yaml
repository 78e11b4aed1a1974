# simulated by pds_sim from /work/main/config/p3d3_like_pitch.yaml
# synthetic flight with sensor noise; the truth is in p3d3_like_flight_truth.yaml

format: pds-drop-record/1
name: "p3d3_like"
description: "simulated by pds_sim from scenario /work/main/config/p3d3_like_pitch.yaml"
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
  - {start_s: 104, area_m2: 76.2, inflate_s: 1.63}
  - {start_s: 108.15, area_m2: 152.4, inflate_s: 1.31}
  - {start_s: 112.78, area_m2: 254, inflate_s: 2.18}
  - {start_s: 119.14, area_m2: 381, inflate_s: 2.03}
  - {start_s: 124.85, area_m2: 508, inflate_s: 2.57}
atmosphere:
  model: us1976
