# What the study derives from the vehicle's measurements at one record sample
# (pds::replay::reduceFlight). NaN where an input was missing or the quantity is undefined.
std_msgs/Header header       # stamp = record time
float64 t_s
int32 stage                  # 0-based, -1 before stage 1
float64 Vz_mps               # -vel_d, positive up
float64 Vh_mps               # horizontal velocity used (wind-corrected where wind is known)
float64 gamma_rad            # flight path angle, negative descending
float64 gamma_smooth_rad
float64 V_r_mps
float64 V_r_smooth_mps
float64 rho_kgpm3            # from the column, else the record's atmosphere
float64 q_pa
float64 area_m2
float64 CL
float64 CD                   # the parafoil's (vehicle drag removed)
float64 CD_system
float64 vehicle_alpha_rad
float64 parafoil_alpha_rad
float64 true_parafoil_pitch_rad
float64 relative_yaw_rad
bool wind_used
bool wind_unreliable
