# A P3D3-like deployment without any effect: the shared sample record's metadata and initial state
# at release, except the vehicle's initial pitch: -12 deg instead of the record's -0.9 deg. It
# settles at the high trim (about 48 deg) and is the clean high-trim flight the tests hide effects
# in (config/p3d3_like.yaml takes the study's path instead). How it gets there: its stage-1
# pitch-down starts from alpha 61 deg instead of 71, and with the smaller, faster stage 1 of P3D3
# the canopy does not carry enough nose-down momentum over the Cm_conf hump between the high trim
# and the unstable trim (31 deg); the dive stalls near 39 deg and returns to the high trim. Without
# an effect, a canopy that has crossed below the unstable trim does not swing back up in this
# model: its low-alpha pendulum mode is heavily damped (lift and drag change with the 28 m lines'
# rotation), see doc/model.md.
format: pds-scenario/1
base: v132.yaml
name: p3d3_like
release_time_s: 104.0
wind: {steady_n_mps: -4.60, steady_e_mps: 1.57}
staging:
  stages:
    - {start_s: 104.00, area_m2: 76.2,  inflate_s: 1.63}
    - {start_s: 108.15, area_m2: 152.4, inflate_s: 1.31}
    - {start_s: 112.78, area_m2: 254.0, inflate_s: 2.18}
    - {start_s: 119.14, area_m2: 381.0, inflate_s: 2.03}
    - {start_s: 124.85, area_m2: 508.0, inflate_s: 2.57}
initial:
  alt_m: 5386.8
  vel_ned_mps: [-6.53, 1.20, 52.21]
  roll_deg: -0.2
  pitch_deg: -12.0
  yaw_deg: -179.8
