# Default X-38 V-132 deployment scenario (format pds-scenario/1).
# Public figures: final canopy area 5468 ft^2 = 508 m^2, five stages over 20-30 s, rigging 9.6 deg,
# hanging 5 deg; the 80%-scale vehicles flew at 15,000-24,000 lb (6,800-10,900 kg): 7,250 kg here.
# The rest (inertias, drag area, line length, span/chord) are documented choices of this project,
# equal to the shared sample records' metadata so that simulated and sample drops are comparable.
format: pds-scenario/1
name: v132
release_time_s: 0.0        # time since vehicle release at which deployment (stage 1) begins
duration_s: 120.0
output_rate_hz: 50.0
gravity_mps2: 9.80665
vehicle:
  mass_kg: 7250.0
  inertia_kgm2: [9500.0, 42000.0, 45000.0]
  drag_area_m2: 14.0
  confluence_to_cg_m: 3.2
  hanging_angle_deg: 5.0
parafoil:
  mass_kg: 300.0
  final_area_m2: 508.0
  span_m: 43.05
  chord_m: 11.8
  line_length_m: 28.0
  rigging_angle_deg: 9.6
  enclosed_volume_per_area_m: 1.062   # 0.09 * chord (Lissaman & Brown)
  # true: the air the canopy takes in is set in motion (-dm/dt (v - wind), -dI/dt omega). With this
  # table it sends the drop to the high trim (doc/enclosed_air.md), so it stays off here.
  enclosed_air_momentum: false
  # true: Lissaman & Brown's apparent mass and inertia tensor through Kirchhoff's equations (the
  # steady Munk moment left in the table). With it the high-trim drops settle low
  # (doc/apparent_mass.md), so it stays off here.
  apparent_mass_tensor: false
  thickness_ratio: 0.15   # t/c of the section
  arc_ratio: 0.1          # arc height / span
  table_includes_munk_moment: true
canopy_derivatives:
  CY_beta: -0.5
  Cl_beta: -0.1
  Cl_p: -0.5
  Cn_beta: 0.05
  Cn_r: -0.1
  Cm_q: -1.0
joint:
  pitch_stiffness_nm_per_rad: 2.0e5
  pitch_damping_nms_per_rad: 4.0e4
  yaw_stiffness_nm_per_rad: 2.0e3
  yaw_damping_nms_per_rad: 4.0e3
wind:
  steady_n_mps: 0.0
  steady_e_mps: 0.0
atmosphere:
  model: us1976
aero:
  table: v132_aero.yaml
staging:
  initial_area_m2: 0.0
  stages:
    - {start_s: 0.00,  area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 4.11,  area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 8.86,  area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 15.22, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 20.77, area_m2: 508.0, inflate_s: 3.12}
initial:
  alt_m: 5566.5
  vel_ned_mps: [3.95, 6.22, 46.39]
  roll_deg: 0.0
  pitch_deg: 2.5
  yaw_deg: 48.9
integrator:
  method: adams
  rel_tol: 1.0e-7
  abs_tol: 1.0e-7
