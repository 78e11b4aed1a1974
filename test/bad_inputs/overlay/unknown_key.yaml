# A key an overlay (a scenario) cannot have.
format: pds-scenario/1
effect:
  - {id: inflation_lag, params: {tau_s: 0.8}}
