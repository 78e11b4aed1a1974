# study_model_search_table.yaml with C_M at 60 deg drawn too, run on the study drops with the
# enclosed air's momentum and the Lissaman-Brown tensor switched on (config/p3d5_study_physics.yaml,
# config/p3d3_study_physics.yaml): can one table with the new physics give the study's
# outcome and settle? (issue 16; doc/study_model.md.) Run by
#   scripts/study_model_search.sh OUT config/studies/study_model_search_physics.yaml \
#     config/p3d5_study_physics.yaml config/p3d3_study_physics.yaml
format: pds-study/1
name: study_model_search_physics
monte_carlo:
  samples: 20000
  seed: 23
  parameters:
    effects.stage_lift_loss.factor: {distribution: uniform, low: 0.5, high: 1.0}
    effects.stage_drag_spike.delta_CD: {distribution: uniform, low: 0.0, high: 0.30}
    effects.stage_drag_spike.duration_s: {distribution: uniform, low: 1.0, high: 4.0}
    aero.CM@10deg: {distribution: uniform, low: -0.05, high: 0.05}
    aero.CM@20deg: {distribution: uniform, low: -0.12, high: 0.0}
    aero.CM@30deg: {distribution: uniform, low: -0.20, high: -0.08}
    aero.CM@40deg: {distribution: uniform, low: -0.24, high: -0.12}
    aero.CM@50deg: {distribution: uniform, low: -0.05, high: 0.02}
    aero.CM@60deg: {distribution: uniform, low: -0.12, high: -0.02}
    aero.CL@40deg: {distribution: uniform, low: 0.35, high: 0.65}
    aero.CL@50deg: {distribution: uniform, low: 0.35, high: 0.6}
    canopy_derivatives.Cm_q: {distribution: uniform, low: -2.0, high: 0.0}
    parafoil.enclosed_volume_per_area_m: {distribution: uniform, low: 0.7, high: 1.4}
record: [settled_alpha, trim, min_alpha, diverged]
