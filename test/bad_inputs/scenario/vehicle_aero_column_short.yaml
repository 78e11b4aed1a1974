# The vehicle's lift column one value short of its alpha breakpoints.
base: ../../../config/v132.yaml
vehicle:
  aero:
    alpha_deg: [0, 30, 60, 90]
    drag_area_m2: [8, 10, 13, 16]
    lift_area_m2: [0, 2, 3]
