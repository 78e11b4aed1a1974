# A word where a parameter value belongs.
format: pds-scenario/1
effects:
  - {id: inflation_lag, params: {tau_s: slow}}
