# A short P3D5-like drop for the tool determinism test: the five stages and a few seconds of the
# settled glide (30 s after release), with the bundled flights' hidden effect so that the diagnosis
# finds a leader (and runs its parallel confounding step).
format: pds-scenario/1
base: ../../config/p3d5_like.yaml
name: short_drop
duration_s: 30.0
effects:
  - {id: inflation_lag, params: {tau_s: 0.8}}
