# An output rate override of 1e-9 Hz.
format: pds-study/1
output_rate_hz: 1.0e-9
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3}
