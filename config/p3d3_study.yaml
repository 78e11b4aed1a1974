# The study model (v132_study.yaml) on the P3D3-like drop: the shared record's initial state at
# release, its stage start times, wind and release time; areas and inflation times are the
# model's. The study: swings below the low trim, then back up past it and settles near 49-50 deg.
format: pds-scenario/1
base: v132_study.yaml
name: p3d3_study
release_time_s: 104.0
wind: {steady_n_mps: -4.60, steady_e_mps: 1.57}
staging:
  stages:
    - {start_s: 104.00, area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 108.15, area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 112.78, area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 119.14, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 124.85, area_m2: 508.0, inflate_s: 3.12}
initial:
  alt_m: 5386.8
  vel_ned_mps: [-6.53, 1.20, 52.21]
  roll_deg: -0.2
  pitch_deg: -0.9
  yaw_deg: -179.8
