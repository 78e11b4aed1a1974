# THE TRUTH behind the bundled synthetic flights (the analyses never read this file): the effect
# hidden in them. Made by scripts/make_bundled_flights.sh.
format: pds-scenario/1
effects:
  - {id: inflation_lag, params: {tau_s: 0.8}}
