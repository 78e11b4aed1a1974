# The metadata of a drop record (spec drop-record.md), so a bag holds everything a record does.
# Latched; republished when a stage fires (stages then carry their fire times).
string name
string description
float64 release_time_s
float64 gravity_mps2
float64 vehicle_mass_kg
float64[3] vehicle_inertia_kgm2     # Ixx, Iyy, Izz about the CG, body axes
float64 vehicle_drag_area_m2
float64 confluence_to_cg_m
float64 parafoil_mass_kg
float64 final_area_m2
float64 span_m
float64 chord_m
float64 line_length_m
float64 rigging_angle_deg
float64 hanging_angle_deg
pds/Stage[] stages
string atmosphere_model             # "us1976", "table" or "" (absent)
float64[] atmosphere_alt_m
float64[] atmosphere_rho_kgpm3
