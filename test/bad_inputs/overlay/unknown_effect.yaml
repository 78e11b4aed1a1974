# An effect id with a typo.
format: pds-scenario/1
effects:
  - {id: inflation_lagg, params: {tau_s: 0.8}}
