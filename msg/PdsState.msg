# The parafoil-vehicle system at one output time: the core's ModelSnapshot, field for field.
# Core conventions: world axes NED (x north, y east, z down), body axes FRD (x forward, y right,
# z down), Z-Y-X Euler angles, SI units, angles in rad. The ENU/FLU views for standard tools are
# the Odometry topics and tf. A publisher that cannot know a field (replay of a drop record)
# sets it to NaN.
std_msgs/Header header               # stamp = sim time (s since vehicle release); frame_id "ned"
float64 t_s                          # sim time, exact (the stamp is rounded to ns)
int32 stage                          # 0-based stage in progress, -1 before stage 1
float64 area_m2                      # inflated canopy area S'
float64 rho_kgpm3                    # air density at the confluence point
float64 parafoil_mass_kg             # canopy structure + enclosed air
float64 added_mass_kg                # apparent mass from effects

# Parafoil (reference point: the canopy quarter chord)
float64[9] parafoil_R_ned_from_frd   # row-major rotation, parafoil body FRD -> NED
geometry_msgs/Vector3 parafoil_euler_rad   # x roll, y pitch, z yaw (Z-Y-X from NED)
geometry_msgs/Vector3 canopy_pos_ned_m
geometry_msgs/Vector3 canopy_vel_ned_mps
geometry_msgs/Vector3 parafoil_rates_frd_radps
geometry_msgs/Vector3 parafoil_inertia_frd_kgm2   # diagonal, about its CG, parafoil body axes
float64 alpha_rad                    # parafoil angle of attack
float64 beta_rad
float64 airspeed_mps
float64 q_pa                         # dynamic pressure at the canopy
float64 CL                           # canopy coefficients after effects
float64 CD
float64 CM                           # about the quarter chord, positive nose up
float64 cm_conf                      # C_m about the confluence point
bool aero_out_of_range               # alpha outside the aero table's breakpoints

# Confluence point (where the lines meet the risers)
geometry_msgs/Vector3 confluence_pos_ned_m
geometry_msgs/Vector3 confluence_vel_ned_mps

# Vehicle (reference point: its CG)
float64[9] vehicle_R_ned_from_frd    # row-major rotation, vehicle body FRD -> NED
geometry_msgs/Vector3 vehicle_euler_rad    # x roll, y pitch, z yaw (Z-Y-X from NED)
geometry_msgs/Vector3 vehicle_pos_ned_m
geometry_msgs/Vector3 vehicle_vel_ned_mps
geometry_msgs/Vector3 vehicle_acc_ned_mps2
geometry_msgs/Vector3 vehicle_specific_force_frd_mps2   # what an accelerometer at the CG reads
geometry_msgs/Vector3 vehicle_rates_frd_radps
float64 vehicle_alpha_rad
float64 vehicle_drag_area_m2
float64 rel_yaw_rad                  # vehicle yaw relative to the parafoil, about the line axis
float64 rel_pitch_rad                # vehicle CG off the line axis

# Air and lines
geometry_msgs/Vector3 wind_ned_mps          # true wind at the vehicle
geometry_msgs/Vector3 sensed_wind_ned_mps   # what the air data system reports
geometry_msgs/Vector3 line_force_ned_n      # force of the lines on the vehicle at the confluence point
