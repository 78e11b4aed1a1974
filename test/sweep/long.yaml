# Enough runs (several seconds) to interrupt one with SIGINT while it works.
format: pds-study/1
name: long
duration_s: 60
grid:
  initial.pitch_deg: {from: -20, to: 20, steps: 2001}
