# The study model's random search (issue 16; the study's own optimiser was a random search): the
# two corrections, the canopy's pitch damping, its enclosed volume and the scale on Lissaman and
# Brown's apparent-mass tensor drawn together, the table held. scripts/study_model_search.sh runs it
# on config/p3d5_study.yaml and config/p3d3_study.yaml (same draws) and keeps a draw when P3D5
# settles low and P3D3 settles high after first swinging below the low trim (doc/study_model.md).
format: pds-study/1
name: study_model_search
monte_carlo:
  samples: 20000
  seed: 29
  parameters:
    effects.stage_lift_loss.factor: {distribution: uniform, low: 0.5, high: 1.0}
    effects.stage_drag_spike.delta_CD: {distribution: uniform, low: 0.0, high: 0.30}
    effects.stage_drag_spike.duration_s: {distribution: uniform, low: 1.0, high: 4.0}
    canopy_derivatives.Cm_q: {distribution: uniform, low: -2.0, high: 0.0}
    parafoil.enclosed_volume_per_area_m: {distribution: uniform, low: 0.7, high: 1.4}
    effects.apparent_mass.k: {distribution: uniform, low: 0.0, high: 1.0}
record: [settled_alpha, trim, min_alpha, diverged]
