# The stage of stage_lift_loss is a discrete choice: it is held under params, never fitted.
format: pds-fit-bounds/1
effects:
  - id: stage_lift_loss
    fit: {stage: {lower: 1, upper: 3}, factor: {}}
