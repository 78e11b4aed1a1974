# Progress of a drop (simulated or replayed) or of a recording, latched. Listeners wait for a
# final state and then for samples_published messages on the state topic; a recorder is complete
# when it holds counts[i] messages of topics[i] for every final status it watches.
std_msgs/Header header
string state                 # "waiting", "running"; final: "ended", "stopped", "failed"; recorder: "recording", "complete"
string scenario
uint32 samples_published
float64 t_s                  # sim time of the last published sample
string ended_by              # "duration", "ground", "end of record", ... or the error
string[] topics              # every topic this run published on (this message included)
uint32[] counts              # messages published on each, up to and including this status
