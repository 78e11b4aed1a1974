# An effect id that is not registered (typo of inflation_lag).
format: pds-fit-bounds/1
effects:
  - id: inflation_lagg
    fit: {tau_s: {lower: 0.1, upper: 3.0}}
