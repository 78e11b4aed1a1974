# Lockstep request of the dynamics to the staging sequencer: advance to t_s and report.
# The staging node answers every request with one StagingStatus carrying the same seq.
uint64 seq
bool reset                   # start a new run: a fresh sequencer, nothing fired, no advance
float64 t_s                  # sim time to advance to (non-decreasing within a run)
float64 dynamic_pressure_pa  # flight condition a condition trigger looks at
