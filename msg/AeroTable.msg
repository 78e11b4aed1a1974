# The parafoil aero database the pds_aero node owns (latched): C_L, C_D and C_M about the
# quarter chord at alpha breakpoints, linear between them, plus the effects switched on.
std_msgs/Header header
uint32 revision              # increments at every (re)load
string name
string source                # file the table came from
string out_of_range          # "hold" or "error"
float64[] CL_alpha_rad
float64[] CL
float64[] CD_alpha_rad
float64[] CD
float64[] CM_alpha_rad
float64[] CM
# Geometry Cm_conf is computed with
float64 line_length_m
float64 chord_m
float64 rigging_angle_rad
pds/EffectSpec[] effects     # the scenario's effects, in order
