# Stage 1 fired at release and 1 s later: until the canopy pulls, only the vehicle's drag brakes the
# fall and the rigid lines push (test_sweep_run_extremes.cpp).
format: pds-study/1
name: stage1_delay_test
duration_s: 20
grid:
  staging.stages[0].start_s: {values: [0.0, 1.0]}
