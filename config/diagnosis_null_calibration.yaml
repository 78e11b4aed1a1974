# The diagnosis' null calibration: held-out gains [%] on flight pairs with no missing effect from a
# model that differs from pds_model in form. Made by scripts/run_null_calibration.sh; read by
# pds_diagnose (--calibration, src/pds_analysis/null_calibration.hpp).
format: pds-null-calibration/1
domain: segmented
segment_window_s: 8.0
generated_by: "7 null pairs of test/foreign/null_calibration.yaml (the foreign model, no effect)"
largest_held_out_pct: [12.13, 19.15, 13.99, 14.43, 12.41, 34.34, 25.29]
held_out_pct:
  "apparent_mass": [0, 0, -0.06362, 0, -0.01144, 0, 0]
  "inflation_lag": [12.13, 19.15, 13.99, 14.43, 12.41, 9.603, 25.29]
  "pitch_damping": [-128.2, -76.34, -137.8, -132.9, -119.2, -0.3796, -50.88]
  "stage_drag_spike(stage=1)": [3.45e-05, 1.32e-05, -3.377, 1.489e-05, -0.01032, 3.854e-06, 1.198e-06]
  "stage_drag_spike(stage=2)": [8.052e-06, 4.566e-06, 1.848e-06, 3.164e-06, 2.234e-06, 1.953e-06, 2.623e-06]
  "stage_drag_spike(stage=3)": [6.216e-07, 4.129e-06, 1.642e-06, 3.853e-06, 5.079e-06, 6.246e-06, 2.106e-06]
  "stage_drag_spike(stage=4)": [-3.65e-06, -3.657e-06, -5.04e-06, -1.88e-06, 1.787e-06, -2.128e-06, -1.291e-06]
  "stage_drag_spike(stage=5)": [1.803e-07, -2.797e-06, -5.995e-06, 1.376e-06, 3.788e-06, -6.85e-06, -1.564e-06]
  "stage_lift_loss(stage=1)": [-1.983, 12.29, -5.425, -1.761, -4.7, 34.34, 21.7]
  "stage_lift_loss(stage=2)": [-442.3, -512.6, -433.1, -270.3, 0.2881, -520.8, -271.7]
  "stage_lift_loss(stage=3)": [-307.4, -306.5, -304.8, -310.7, -294.5, -301.7, -309.4]
  "stage_lift_loss(stage=4)": [-216, -220.8, -220, -238.6, -236.9, -212.1, -236.5]
  "stage_lift_loss(stage=5)": [-3231, -3256, -3242, -3217, -3247, -3239, -3245]
  "wind_estimate_error": [0.2271, 0.07944, 0.2425, 0.2097, 0.2217, 0.001256, 0.0601]
  "yaw_vehicle_drag": [0.03688, 0.143, 0.01933, 0.04218, 0.02392, 0.02387, 0.2377]
