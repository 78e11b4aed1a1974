# A P3D3-like deployment by the path the study describes: the shared sample record's metadata and
# initial state at release (initial vehicle pitch -0.9 deg), plus the second-stage drag spike the
# study hard-coded to match P3D3 ("during second stage, a drag increase was hard coded into the
# program"; the shared README's +0.20 for the first 4 s of stage 2). Stage 1 swings the parafoil
# alpha from 72 deg to below 15 deg in 3.2 s (down to 1.4 deg), like p3d5_like; then the drag
# spike pitches the canopy back up past the low and the unstable trim (60 deg at 1.4 s into
# stage 2) and it settles at the high trim (47.96 deg). Any spike of 0.08 or more (1 to 4 s long)
# takes this path; without it the drop settles at the low trim. config/p3d3_like_pitch.yaml
# reaches the high trim without an effect.
format: pds-scenario/1
base: p3d3_like_pitch.yaml
initial:
  pitch_deg: -0.9
effects:
  - {id: stage_drag_spike, params: {stage: 2, delta_CD: 0.20, duration_s: 4.0}}
