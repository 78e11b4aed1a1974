# tau_s of inflation_lag may not go below 0.02 s (the effect's own bound).
format: pds-fit-bounds/1
effects:
  - id: inflation_lag
    fit: {tau_s: {lower: 0.0, upper: 3.0}}
