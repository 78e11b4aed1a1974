# p3d3_study.yaml with the enclosed air's momentum and the Lissaman-Brown apparent-mass tensor on:
# the drop of study_model_search_physics.yaml (a search, not a shipped model; doc/study_model.md).
format: pds-scenario/1
base: p3d3_study.yaml
name: p3d3_study_physics
parafoil:
  enclosed_air_momentum: true
  apparent_mass_tensor: true
