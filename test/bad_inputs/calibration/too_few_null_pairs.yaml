format: pds-null-calibration/1
domain: segmented
segment_window_s: 8.0
parafoil_pitch: true_parafoil_pitch
largest_held_out_pct: [12, 19]
held_out_pct:
  "inflation_lag": [12, 19]
