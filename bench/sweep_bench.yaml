# The sweep benchmark (scripts/bench_sweep.sh): 200 drops of the default scenario as it is
# (120 s, 50 Hz outputs), initial pitch from -10 to +10 deg so both trims are in the mix.
format: pds-study/1
name: sweep_bench
grid:
  initial.pitch_deg: {from: -10, to: 10, steps: 200}
