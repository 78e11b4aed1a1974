# One run at p3d3_study's own initial pitch, 20 s (test_sweep_run_extremes.cpp).
format: pds-study/1
name: own_pitch_test
duration_s: 20
grid:
  initial.pitch_deg: {values: [-0.9]}
