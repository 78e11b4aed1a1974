# The diagnosis' null calibration: held-out gains [%] on flight pairs with no missing effect from a
# model that differs from pds_model in form. Made by scripts/run_null_calibration.sh; read by
# pds_diagnose (--calibration, src/pds_analysis/identification/null_calibration.hpp).
format: pds-null-calibration/1
domain: segmented
segment_window_s: 8.0
parafoil_pitch: true_parafoil_pitch
generated_by: "12 null pairs of test/foreign/null_calibration.yaml (the foreign model, no effect)"
largest_held_out_pct: [12.15, 19.17, 13.99, 14.43, 12.41, 34.34, 25.31, 13.22, 13.11, 15.57, 12, 13.43]
held_out_pct:
  "apparent_mass": [-0.353, -1.34, 0, -0.4384, 0, -2.844, -1.626, 0, 0, 0, -0.381, -0.8301]
  "inflation_lag": [12.15, 19.17, 13.99, 14.43, 12.41, 9.607, 25.31, 13.22, 13.11, 15.57, 12, 13.43]
  "pitch_damping": [-128.2, -76.34, -137.8, -132.9, -119.2, -0.3791, -50.88, -121.9, -134.9, -139.7, -109.8, -113.2]
  "stage_drag_spike(stage=1)": [5.989e-05, 1.728e-05, -2.729, -3.2, -0.002567, 1.489e-07, 1.198e-06, -0.09554, -0.001011, -0.0007649, -2.557e-05, 1.781e-05]
  "stage_drag_spike(stage=2)": [4.913e-06, 4.566e-06, 1.495e-06, 3.163e-06, 2.233e-06, 1.948e-06, 2.625e-06, 3.093e-06, 1.433e-06, 5.171e-06, 3.67e-06, 3.584e-06]
  "stage_drag_spike(stage=3)": [6.201e-07, 4.128e-06, 1.642e-06, 3.853e-06, 5.079e-06, 6.246e-06, 2.106e-06, 2.229e-06, 1.279e-06, 2.92e-06, 3.054e-06, 4.818e-06]
  "stage_drag_spike(stage=4)": [-3.651e-06, -3.657e-06, -5.503e-06, -1.88e-06, 1.787e-06, -2.128e-06, -1.291e-06, 1.425e-06, -1.41e-06, -2.167e-06, 1.934e-06, -3.059e-06]
  "stage_drag_spike(stage=5)": [3.449e-07, -9.03e-07, -3.067e-06, 5.186e-06, 1.77e-06, -2.047e-06, -1.563e-06, 2.822e-06, 2.45e-06, -4.514e-06, 3.594e-07, 4.238e-06]
  "stage_lift_loss(stage=1)": [-1.98, 12.29, -5.423, -1.757, -4.697, 34.34, 21.7, -4.578, -6.145, -5.954, -3.701, 3.259]
  "stage_lift_loss(stage=2)": [-442.4, -512.7, -433.2, -270.3, 0.2879, -520.9, -271.8, 0.1948, -436.4, -264.2, 1.187, -481.7]
  "stage_lift_loss(stage=3)": [-307.4, -306.6, -304.8, -310.7, -294.5, -301.7, -309.4, -292.8, -307.8, -305.8, -293.2, -306]
  "stage_lift_loss(stage=4)": [-216, -220.8, -220, -238.6, -237, -212.1, -236.5, -239, -218.9, -238, -232.1, -215.1]
  "stage_lift_loss(stage=5)": [-3232, -3256, -3242, -3217, -3247, -3240, -3245, -3242, -3249, -3218, -3239, -3215]
  "wind_estimate_error": [0.3619, 0.1411, 0.3285, 0.3315, 0.3489, 0.001298, 0.1106, 0.3474, 0.3872, 0.3754, 0.2219, 0.2421]
  "yaw_vehicle_drag": [0.03637, 0.1458, 0.01927, 0.04295, 0.02371, 0.02364, 0.2315, 0.0207, 0.02372, 0.02428, 0.04457, 0.06658]
