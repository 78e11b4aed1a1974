# 1e5 s at 1 kHz over the scenario: 1e8 output samples.
format: pds-study/1
duration_s: 1.0e5
output_rate_hz: 1000
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
