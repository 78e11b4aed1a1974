# 1e5 s at 1 kHz: 1e8 output samples, past the 1e7 bound.
base: ../../../config/v132.yaml
duration_s: 1.0e5
output_rate_hz: 1000
