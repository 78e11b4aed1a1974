# The study model (v132_study.yaml) on the P3D5-like drop: the shared record's initial state at
# release, its stage start times, wind and release time. The study: settles near 8.5-9 deg.
format: pds-scenario/1
base: v132_study.yaml
name: p3d5_study
release_time_s: 104.0
wind: {steady_n_mps: 0.46, steady_e_mps: 1.70}
staging:
  stages:
    - {start_s: 104.00, area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 108.11, area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 112.86, area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 119.22, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 124.77, area_m2: 508.0, inflate_s: 3.12}
initial:
  alt_m: 5566.5
  vel_ned_mps: [3.95, 6.22, 46.39]
  roll_deg: -0.2
  pitch_deg: 2.5
  yaw_deg: 48.9
