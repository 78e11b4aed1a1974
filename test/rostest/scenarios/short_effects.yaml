# short_p3d5 with the two deployment effects the shared records were made with: C_L x 0.55 in
# stage 1 (unformed canopy) and C_D + 0.20 over the first 4 s of stage 2 (canopy deformation).
format: pds-scenario/1
base: short_p3d5.yaml
name: short_effects
effects:
  - {id: stage_lift_loss, params: {stage: 1, factor: 0.55}}
  - {id: stage_drag_spike, params: {stage: 2, delta_CD: 0.20, duration_s: 4.0}}
