# The second effect has parameters but no id.
format: pds-scenario/1
effects:
  - {id: inflation_lag, params: {tau_s: 0.8}}
  - {params: {factor: 0.9}}
