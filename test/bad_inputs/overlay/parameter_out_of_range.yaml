# A negative time constant.
format: pds-scenario/1
effects:
  - {id: inflation_lag, params: {tau_s: -0.8}}
