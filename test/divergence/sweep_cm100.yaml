# Four runs of near_tumbling.yaml: two that trim and two that tumble (diverge) at CM@100deg >= 3.
format: pds-study/1
name: cm100_faults
duration_s: 30
grid:
  aero.CM@100deg: {values: [-0.05, 1.0, 3.0, 5.0]}
