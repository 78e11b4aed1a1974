# The study model's basins (issue 16): initial vehicle pitch x stage-2 start, every point flown to
# its trim. Run it on each study drop (its own wind, speed and stage-1 start at 104 s):
#   rosrun pds pds_sweep --model config/p3d3_study.yaml --study config/studies/study_basin.yaml --out output/basin_p3d3
# The map marks each drop's own point (P3D5 at 2.5 deg, 108.11 s; P3D3 at -0.9 deg, 108.15 s) and
# the nearest change of trim along each axis; doc/study_model.md reads the maps.
format: pds-study/1
name: study_basin
grid:
  initial.pitch_deg: {from: -8, to: 8, steps: 17}
  staging.stages[1].start_s: {from: 107.6, to: 108.8, steps: 13}
record: [settled_alpha, trim, min_alpha, peak_line_load, diverged]
