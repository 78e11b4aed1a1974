# The study's final PDS model: ONE aerodynamic table (v132_study_aero.yaml: v132.yaml's with its
# high trim moved to the study's P3D3 trim) and both corrections the study
# hard-coded, a lower C_L in stage 1 ("the lift of the parafoil for the first stage was hard coded
# in as a lower value") and a C_D spike in stage 2 ("during second stage, a drag increase was hard
# coded into the program"). config/p3d5_study.yaml and config/p3d3_study.yaml fly it with each
# drop's own initial state, stage start times, wind and release time; areas and inflation times
# are the model's. P3D5 settles low; P3D3 swings below the low trim, then back past it and settles
# high. The model carries the air the canopy moves: the enclosed air's momentum, and Lissaman and
# Brown's apparent-mass tensor at 0.35 of its value (the random search
# config/studies/study_model_search.yaml draws that scale too, and finds the study's outcome only
# from 0.15 to 0.45: with more, P3D3's high trim becomes a limit cycle; doc/study_model.md).
format: pds-scenario/1
base: v132.yaml
name: v132_study
aero:
  table: v132_study_aero.yaml
parafoil:
  enclosed_volume_per_area_m: 0.952   # 0.081 c (v132.yaml: 0.09 c)
  enclosed_air_momentum: true
canopy_derivatives:
  Cm_q: -0.39                         # v132.yaml: -1.0
effects:
  - {id: stage_lift_loss, params: {stage: 1, factor: 0.992}}
  - {id: stage_drag_spike, params: {stage: 2, delta_CD: 0.081, duration_s: 1.12}}
  - {id: apparent_mass, params: {k: 0.35}}   # x Lissaman-Brown's tensor (parafoil.apparent_mass_tensor stays off)
