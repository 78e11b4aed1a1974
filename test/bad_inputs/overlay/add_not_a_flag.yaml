# A word where add's true or false belongs.
format: pds-scenario/1
effects:
  - {id: inflation_lag, params: {tau_s: 0.8}, add: twice}
