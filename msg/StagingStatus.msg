# The staging sequencer's state after a request (also its answer in the lockstep protocol).
std_msgs/Header header       # stamp = t_s
uint64 seq                   # the request this answers
float64 t_s
pds/StageEvent[] fired       # stages fired by this request (at or before t_s)
bool has_next_timed_start
float64 next_timed_start_s   # next time-triggered stage start (the integrator stops there)
int32 current_stage          # 0-based, -1 before stage 1
float64 area_m2              # S'(t_s) of the realised schedule
string state                 # awaiting_deployment, inflating, holding or complete
float64 initial_area_m2
pds/Stage[] realised         # stages fired so far; start_s is the fire time
int32 planned_stages         # stages in the (possibly combined) schedule
string error                 # non-empty when the request could not be served (then nothing fired)
