format: pds-drop-record/1
name: tiny
release_time_s: 0.0
vehicle:
  mass_kg: 7000.0
  inertia_kgm2: [9000.0, 60000.0, 62000.0]
  drag_area_m2: 4.0
  confluence_to_cg_m: 3.0
parafoil:
  mass_kg: 300.0
  final_area_m2: 508.0
  span_m: 43.0
  chord_m: 12.0
  line_length_m: 30.0
  rigging_angle_deg: 9.6
  hanging_angle_deg: 5.0
stages:
  - {start_s: 0.0, area_m2: 60.0, inflate_s: 2.0}
  - {start_s: 6.0, area_m2: 140.0, inflate_s: 1.5}
  - {start_s: 12.0, area_m2: 508.0, inflate_s: 3.0}
