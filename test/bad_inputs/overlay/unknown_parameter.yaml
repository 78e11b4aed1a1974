# A parameter the effect does not have.
format: pds-scenario/1
effects:
  - {id: inflation_lag, params: {tau: 0.8}}
