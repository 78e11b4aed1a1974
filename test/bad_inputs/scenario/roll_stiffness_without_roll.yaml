# A roll stiffness for the risers while the vehicle's roll is locked (no joint.vehicle_roll).
base: ../../../config/v132.yaml
joint:
  roll_stiffness_nm_per_rad: 2.0e5
