# Initial vehicle pitch from -20 to +20 deg, 2 deg apart, on the default scenario: the trim
# changes from high to low somewhere in between.
format: pds-study/1
name: pitch_grid_test
duration_s: 60
grid:
  initial.pitch_deg: {from: -20, to: 20, steps: 21}
