# An output rate of 1e-9 Hz: less than one sample in the flight.
base: ../../../config/v132.yaml
output_rate_hz: 1.0e-9
