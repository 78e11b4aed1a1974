# Progress of a drop (simulated or replayed), latched. Listeners wait for state "ended" and then
# for samples_published messages on the state topic.
std_msgs/Header header
string state                 # "waiting" (for subscribers), "running", "ended" or "failed"
string scenario
uint32 samples_published
float64 t_s                  # sim time of the last published sample
string ended_by              # "duration", "ground", "end of record" or the error
