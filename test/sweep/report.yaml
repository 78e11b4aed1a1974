# A small 2-D grid with the combined-stages comparison: every plot of the report has something.
format: pds-study/1
name: report_test
duration_s: 30
grid:
  initial.pitch_deg: {values: [-8, 0, 6]}
  staging.stages[1].start_s: {values: [3.5, 4.5]}
compare_combined: [1]
