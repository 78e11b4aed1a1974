# The default scenario with the tumbling table (tumbling_aero.yaml): a run that diverges.
format: pds-scenario/1
base: ../../config/v132.yaml
name: tumbling_canopy
duration_s: 30.0
aero:
  table: tumbling_aero.yaml
