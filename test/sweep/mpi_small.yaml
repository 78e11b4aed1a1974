# 12 runs for the MPI and resume tests: four initial pitches across the trim boundary, three stage-2
# starts (3.0 s is before stage 1 has finished inflating: an invalid run).
format: pds-study/1
name: mpi_small
duration_s: 30
grid:
  initial.pitch_deg: {values: [-8, -4, 0, 4]}
  staging.stages[1].start_s: {values: [3.0, 4.11, 5.0]}
