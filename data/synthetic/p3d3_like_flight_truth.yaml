format: pds-synthetic-truth/1
scenario: "/work/main/config/p3d3_like_pitch.yaml"
overlays: ["/work/main/data/synthetic/truth_overlay.yaml"]
effects:
  - id: inflation_lag
    params: {tau_s: 0.80000000000000004}
sensor_noise:
  seed: 2026
  alt_m: 1.5
  vel_mps: 0.10000000000000001
  attitude_deg: 0.20000000000000001
  wind_mps: 0.14999999999999999
  accel_mps2: 0.080000000000000002
  rate_dps: 0.14999999999999999
  rho_kgpm3: 0
