# Stages 1 and 2 combined against separate, at initial pitches in the high-trim and low-trim ranges.
format: pds-study/1
name: combined_test
duration_s: 30
grid:
  initial.pitch_deg: {values: [-12, -4, 0, 2.5, 8]}
compare_combined: [1]
