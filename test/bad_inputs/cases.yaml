# The bad-input corpus: every case is one malformed input and the message it must produce.
# test/unit/test_bad_input_corpus.cpp runs every tool that reads the case's kind on it (see
# README.md here) and checks that each refuses it with a normal non-zero exit, a message naming
# the file (`names`, default `input`) and containing every `message` fragment, no crash and no
# output left behind. Paths are relative to this file. `where: whole file` marks the cases whose
# fault is the whole file (no line or key to name); every other case names a line or a key.
# Cases of kind record_* reuse test/bad_records/ (test_drop_record.cpp checks them against the
# reader alone); `input` is the record as the tools are given it (the stem).
format: pds-bad-inputs/1
cases:
  - case: csv_time_not_increasing
    kind: record_csv
    input: ../bad_records/csv_time_not_increasing
    names: ../bad_records/csv_time_not_increasing.csv
    wrong: "time_s goes back from 12.5 to 12.4"
    message: ["line 5", "time_s must strictly increase, got 12.4 after 12.5"]
  - case: csv_not_a_number
    kind: record_csv
    input: ../bad_records/csv_not_a_number
    names: ../bad_records/csv_not_a_number.csv
    wrong: "text where a number belongs"
    message: ["line 4", "vel_n_mps", "expected a finite number", "'fast'"]
  - case: csv_non_finite_number
    kind: record_csv
    input: ../bad_records/csv_non_finite_number
    names: ../bad_records/csv_non_finite_number.csv
    wrong: "'nan' written out (an empty field is the way to say missing)"
    message: ["line 5", "pitch_deg", "'nan'"]
  - case: csv_missing_required_column
    kind: record_csv
    input: ../bad_records/csv_missing_required_column
    names: ../bad_records/csv_missing_required_column.csv
    wrong: "yaw_deg absent from the header"
    message: ["line 2", "missing required column", "yaw_deg"]
  - case: csv_wrong_field_count
    kind: record_csv
    input: ../bad_records/csv_wrong_field_count
    names: ../bad_records/csv_wrong_field_count.csv
    wrong: "a row one field short"
    message: ["line 4", "expected 8", "found 7"]
  - case: csv_duplicate_column
    kind: record_csv
    input: ../bad_records/csv_duplicate_column
    names: ../bad_records/csv_duplicate_column.csv
    wrong: "vel_d_mps named twice"
    message: ["line 2", "duplicate column 'vel_d_mps'"]
  - case: csv_empty_time
    kind: record_csv
    input: ../bad_records/csv_empty_time
    names: ../bad_records/csv_empty_time.csv
    wrong: "a row without time_s"
    message: ["line 4", "time_s", "empty field"]
  - case: csv_no_data_rows
    kind: record_csv
    input: ../bad_records/csv_no_data_rows
    names: ../bad_records/csv_no_data_rows.csv
    wrong: "a header and no samples"
    where: whole file
    message: ["no data rows"]
  - case: csv_no_header
    kind: record_csv
    input: ../bad_records/csv_no_header
    names: ../bad_records/csv_no_header.csv
    wrong: "nothing but comments"
    where: whole file
    message: ["no header line"]
  - case: csv_blank_line_inside
    kind: record_csv
    input: ../bad_records/csv_blank_line_inside
    names: ../bad_records/csv_blank_line_inside.csv
    wrong: "a blank line between samples"
    message: ["line 4", "empty line inside the data"]
  - case: csv_missing_partner
    kind: record_csv
    input: ../bad_records/csv_missing_partner
    names: ../bad_records/csv_missing_partner.csv
    wrong: "NAME.yaml without its NAME.csv"
    where: whole file
    message: ["file not found"]
  - case: yaml_missing_partner
    kind: record_yaml
    input: ../bad_records/yaml_missing_partner
    names: ../bad_records/yaml_missing_partner.yaml
    wrong: "NAME.csv without its NAME.yaml"
    where: whole file
    message: ["file not found"]
  - case: yaml_wrong_format
    kind: record_yaml
    input: ../bad_records/yaml_wrong_format
    names: ../bad_records/yaml_wrong_format.yaml
    wrong: "format version 2"
    message: ["key format", "expected 'pds-drop-record/1'", "'pds-drop-record/2'", "line 1"]
  - case: yaml_missing_key
    kind: record_yaml
    input: ../bad_records/yaml_missing_key
    names: ../bad_records/yaml_missing_key.yaml
    wrong: "vehicle.mass_kg absent"
    message: ["key vehicle.mass_kg", "required key is missing"]
  - case: yaml_negative_area
    kind: record_yaml
    input: ../bad_records/yaml_negative_area
    names: ../bad_records/yaml_negative_area.yaml
    wrong: "a negative stage area"
    message: ["key stages[1].area_m2", "expected a number > 0", "'-140.0'", "line 19"]
  - case: yaml_stage_starts_not_increasing
    kind: record_yaml
    input: ../bad_records/yaml_stage_starts_not_increasing
    names: ../bad_records/yaml_stage_starts_not_increasing.yaml
    wrong: "stage 3 starts before stage 2"
    message: ["key stages[2].start_s", "strictly increase", "'5.0'"]
  - case: yaml_negative_inflate
    kind: record_yaml
    input: ../bad_records/yaml_negative_inflate
    names: ../bad_records/yaml_negative_inflate.yaml
    wrong: "a negative inflation time"
    message: ["key stages[0].inflate_s", ">= 0", "'-1'"]
  - case: yaml_syntax_error
    kind: record_yaml
    input: ../bad_records/yaml_syntax_error
    names: ../bad_records/yaml_syntax_error.yaml
    wrong: "a tab in the indentation (YAML syntax error)"
    message: ["line 7", "not valid YAML"]
  - case: yaml_inertia_not_three
    kind: record_yaml
    input: ../bad_records/yaml_inertia_not_three
    names: ../bad_records/yaml_inertia_not_three.yaml
    wrong: "two inertia components"
    message: ["key vehicle.inertia_kgm2", "3 numbers", "a list of 2 item(s)"]
  - case: yaml_empty_stages
    kind: record_yaml
    input: ../bad_records/yaml_empty_stages
    names: ../bad_records/yaml_empty_stages.yaml
    wrong: "no stage at all"
    message: ["key stages", "non-empty list"]
  - case: yaml_text_for_number
    kind: record_yaml
    input: ../bad_records/yaml_text_for_number
    names: ../bad_records/yaml_text_for_number.yaml
    wrong: "a word where a number belongs"
    message: ["key parafoil.span_m", "expected a finite number", "'wide'"]
  - case: yaml_unknown_atmosphere_model
    kind: record_yaml
    input: ../bad_records/yaml_unknown_atmosphere_model
    names: ../bad_records/yaml_unknown_atmosphere_model.yaml
    wrong: "an atmosphere model that does not exist"
    message: ["key atmosphere.model", "'us1976' or 'table'", "'isa'"]
  - case: yaml_table_length_mismatch
    kind: record_yaml
    input: ../bad_records/yaml_table_length_mismatch
    names: ../bad_records/yaml_table_length_mismatch.yaml
    wrong: "density table shorter than its altitudes"
    message: ["key atmosphere.table.rho_kgpm3", "as many densities as altitudes (3)", "found 2"]
  - case: yaml_duplicate_key
    kind: record_yaml
    input: ../bad_records/yaml_duplicate_key
    names: ../bad_records/yaml_duplicate_key.yaml
    wrong: "parafoil.chord_m given twice"
    message: ["key parafoil.chord_m", "duplicate key"]
  - case: csv_infinite_time
    kind: record_csv
    input: record/csv_infinite_time
    names: record/csv_infinite_time.csv
    wrong: "time_s written as inf"
    message: ["line 5", "time_s", "expected a finite number", "'inf'"]
  - case: csv_unknown_columns_only
    kind: record_csv
    input: record/csv_unknown_columns_only
    names: record/csv_unknown_columns_only.csv
    wrong: "a header of names the format does not know"
    message: ["line 1", "missing required column", "time_s", "yaw_deg"]
  - case: yaml_hanging_angle_too_large
    kind: record_yaml
    input: record/yaml_hanging_angle_too_large
    names: record/yaml_hanging_angle_too_large.yaml
    wrong: "a hanging angle of 95 deg"
    message: ["key parafoil.hanging_angle_deg", "between -90 and 90", "'95.0'", "line 16"]
  - case: yaml_table_with_us1976
    kind: record_yaml
    input: record/yaml_table_with_us1976
    names: record/yaml_table_with_us1976.yaml
    wrong: "a density table under model us1976"
    message: ["key atmosphere.table", "only read with 'model: table'"]
  - case: scenario_wrong_format
    kind: scenario
    input: scenario/wrong_format.yaml
    wrong: "format version 2"
    message: ["key format", "expected 'pds-scenario/1'", "'pds-scenario/2'"]
  - case: scenario_unknown_key
    kind: scenario
    input: scenario/unknown_key.yaml
    wrong: "vehicle.mas_kg, a typo of mass_kg"
    message: ["key vehicle.mas_kg", "unknown key", "mass_kg"]
  - case: scenario_negative_mass
    kind: scenario
    input: scenario/negative_mass.yaml
    wrong: "a negative vehicle mass"
    message: ["key vehicle.mass_kg", "expected a positive number", "-7250"]
  - case: scenario_text_for_number
    kind: scenario
    input: scenario/text_for_number.yaml
    wrong: "a word for the initial altitude"
    message: ["key initial.alt_m", "expected a number", "'high'"]
  - case: scenario_switch_not_true_or_false
    kind: scenario
    input: scenario/switch_not_true_or_false.yaml
    wrong: "a word for the enclosed-air momentum switch"
    message: ["key parafoil.enclosed_air_momentum", "expected true or false", "'sometimes'"]
  - case: scenario_thickness_ratio_past_half
    kind: scenario
    input: scenario/thickness_ratio_past_half.yaml
    wrong: "a canopy section thicker than half its chord"
    message: ["key parafoil.thickness_ratio", "expected 0.01 to 0.5", "got 0.9"]
  - case: scenario_vehicle_aero_column_short
    kind: scenario
    input: scenario/vehicle_aero_column_short.yaml
    wrong: "a vehicle lift column shorter than its alpha breakpoints"
    message: ["key vehicle.aero.lift_area_m2", "expected 4 values (one per alpha_deg)", "got 3"]
  - case: scenario_velocity_not_three
    kind: scenario
    input: scenario/velocity_not_three.yaml
    wrong: "an initial velocity of two components"
    message: ["key initial.vel_ned_mps", "expected 3 numbers", "got 2"]
  - case: scenario_stage_area_not_increasing
    kind: scenario
    input: scenario/stage_area_not_increasing.yaml
    wrong: "stage 3 smaller than stage 2"
    message: ["key staging.stages[2].area_m2", "larger than the previous stage's 177.8", "got 150"]
  - case: scenario_stage_overlaps_inflation
    kind: scenario
    input: scenario/stage_overlaps_inflation.yaml
    wrong: "stage 2 starts while stage 1 inflates"
    message: ["key staging.stages[1].start_s", "after the previous stage finished inflating (3.09 s)", "got 2"]
  - case: scenario_combine_out_of_range
    kind: scenario
    input: scenario/combine_out_of_range.yaml
    wrong: "combine names stage 5 of 5"
    message: ["key staging.combine", "expected stage numbers from 1 to 4", "got 5"]
  - case: scenario_combine_inflation_unknown
    kind: scenario
    input: scenario/combine_inflation_unknown.yaml
    wrong: "combine_inflation: instant"
    message: ["key staging.combine_inflation", "expected 'fill_distance' or 'sum_of_times'", "got 'instant'"]
  - case: scenario_line_damping_without_stiffness
    kind: scenario
    input: scenario/line_damping_without_stiffness.yaml
    wrong: "damping for the stretch of rigid lines"
    message: ["key lines.damping_ns_per_m", "needs lines.stiffness_n_per_m > 0"]
  - case: scenario_roll_stiffness_without_roll
    kind: scenario
    input: scenario/roll_stiffness_without_roll.yaml
    wrong: "a roll stiffness with the vehicle's roll locked"
    message: ["key joint.roll_stiffness_nm_per_rad", "needs joint.vehicle_roll: true"]
  - case: scenario_missing_base
    kind: scenario
    input: scenario/missing_base.yaml
    wrong: "a base file that does not exist"
    message: ["key base", "no_such_base.yaml", "does not exist"]
  - case: scenario_missing_aero_table
    kind: scenario
    input: scenario/missing_aero_table.yaml
    wrong: "an aero table file that does not exist"
    message: ["key aero.table", "no_such_table.yaml", "does not exist"]
  - case: scenario_unknown_integrator
    kind: scenario
    input: scenario/unknown_integrator.yaml
    wrong: "integrator method rk4"
    message: ["key integrator.method", "expected 'adams' or 'bdf'", "'rk4'"]
  - case: scenario_syntax_error
    kind: scenario
    input: scenario/syntax_error.yaml
    wrong: "a tab in the indentation"
    message: ["line 4", "YAML syntax error"]
  - case: scenario_last_area_exceeds_canopy
    kind: scenario
    input: scenario/last_area_exceeds_canopy.yaml
    wrong: "final_area_m2 below the last stage area"
    message: ["key staging.stages", "exceeds parafoil.final_area_m2"]
  - case: scenario_empty
    kind: scenario
    input: scenario/empty.yaml
    wrong: "an empty file"
    where: whole file
    message: ["expected a mapping of scenario keys"]
  - case: scenario_a_list
    kind: scenario
    input: scenario/a_list.yaml
    wrong: "a list instead of a mapping"
    where: whole file
    message: ["expected a mapping of scenario keys"]
  - case: aero_table_wrong_format
    kind: aero_table
    input: aero_table/wrong_format.yaml
    wrong: "format version 2"
    message: ["key format", "expected 'pds-aero-table/1'", "'pds-aero-table/2'"]
  - case: aero_table_breakpoints_not_increasing
    kind: aero_table
    input: aero_table/breakpoints_not_increasing.yaml
    wrong: "C_L breakpoints 10 then 5 deg"
    message: ["key CL.alpha_deg[4]", "breakpoints must strictly increase", "got 5 after 10"]
  - case: aero_table_length_mismatch
    kind: aero_table
    input: aero_table/length_mismatch.yaml
    wrong: "C_D one value short"
    message: ["key CD", "alpha_deg has 12 entries but values has 11"]
  - case: aero_table_non_finite_value
    kind: aero_table
    input: aero_table/non_finite_value.yaml
    wrong: "a C_M value .nan"
    message: ["key CM.values[2]", "expected a finite number", "'.nan'"]
  - case: aero_table_unknown_out_of_range
    kind: aero_table
    input: aero_table/unknown_out_of_range.yaml
    wrong: "out_of_range: clamp"
    message: ["key out_of_range", "expected 'hold'", "or 'error'", "'clamp'"]
  - case: aero_table_missing_coefficient
    kind: aero_table
    input: aero_table/missing_coefficient.yaml
    wrong: "no CM table"
    message: ["key CM", "required key is missing"]
  - case: aero_table_text_for_number
    kind: aero_table
    input: aero_table/text_for_number.yaml
    wrong: "a word among the C_L values"
    message: ["key CL.values[4]", "expected a number", "'high'"]
  - case: aero_table_empty
    kind: aero_table
    input: aero_table/empty.yaml
    wrong: "an empty file"
    where: whole file
    message: ["expected a mapping with keys format, CL, CD, CM"]
  - case: overlay_unknown_effect
    kind: overlay
    input: overlay/unknown_effect.yaml
    wrong: "effect id inflation_lagg"
    message: ["key effects[0].id", "unknown effect 'inflation_lagg'", "inflation_lag"]
  - case: overlay_unknown_parameter
    kind: overlay
    input: overlay/unknown_parameter.yaml
    wrong: "parameter tau for tau_s"
    message: ["key effects[0].params.tau", "has no parameter 'tau'", "tau_s"]
  - case: overlay_parameter_out_of_range
    kind: overlay
    input: overlay/parameter_out_of_range.yaml
    wrong: "a negative time constant"
    message: ["key effects[0].params.tau_s", "must lie in [0.02, 6] s", "got -0.8"]
  - case: overlay_parameter_not_a_number
    kind: overlay
    input: overlay/parameter_not_a_number.yaml
    wrong: "a word for tau_s"
    message: ["key effects[0].params.tau_s", "expected a number", "'slow'"]
  - case: overlay_add_not_a_flag
    kind: overlay
    input: overlay/add_not_a_flag.yaml
    wrong: "a word for add"
    message: ["key effects[0].add", "expected true or false", "'twice'"]
  - case: overlay_effects_not_a_list
    kind: overlay
    input: overlay/effects_not_a_list.yaml
    wrong: "effects as one mapping"
    message: ["key effects", "expected a list"]
  - case: overlay_missing_id
    kind: overlay
    input: overlay/missing_id.yaml
    wrong: "the second effect has no id"
    message: ["key effects[1].id", "required key is missing"]
  - case: overlay_unknown_key
    kind: overlay
    input: overlay/unknown_key.yaml
    wrong: "effect: for effects:"
    message: ["key effect", "unknown key", "effects"]
  - case: overlay_empty
    kind: overlay
    input: overlay/empty.yaml
    wrong: "an empty file"
    where: whole file
    message: ["expected a mapping of scenario keys"]
  - case: overlay_a_list
    kind: overlay
    input: overlay/a_list.yaml
    wrong: "a bare list of effects, without effects:"
    where: whole file
    message: ["expected a mapping of scenario keys"]
  - case: study_wrong_format
    kind: study
    input: study/wrong_format.yaml
    wrong: "format version 2"
    message: ["key format", "expected 'pds-study/1'", "'pds-study/2'"]
  - case: study_unknown_parameter
    kind: study
    input: study/unknown_parameter.yaml
    wrong: "initial.pich_deg"
    message: ["key grid.initial.pich_deg", "initial.pitch_deg"]
  - case: study_steps_not_whole
    kind: study
    input: study/steps_not_whole.yaml
    wrong: "steps: 2.5"
    message: ["key grid.initial.pitch_deg.steps", "expected a whole number", "got 2.5"]
  - case: study_grid_and_monte_carlo
    kind: study
    input: study/grid_and_monte_carlo.yaml
    wrong: "both sections"
    message: ["key monte_carlo", "either a grid or a Monte Carlo study"]
  - case: study_unknown_distribution
    kind: study
    input: study/unknown_distribution.yaml
    wrong: "distribution: gaussian"
    message: ["key monte_carlo.parameters.initial.pitch_deg.distribution", "expected normal, uniform or lognormal", "'gaussian'"]
  - case: study_negative_sigma
    kind: study
    input: study/negative_sigma.yaml
    wrong: "sigma: -6"
    message: ["key monte_carlo.parameters.initial.pitch_deg.sigma", "expected a positive sigma"]
  - case: study_negative_seed
    kind: study
    input: study/negative_seed.yaml
    wrong: "seed: -1"
    message: ["key monte_carlo.seed", "expected a whole number from 0", "'-1'"]
  - case: study_unknown_quantity
    kind: study
    input: study/unknown_quantity.yaml
    wrong: "record: peak_load"
    message: ["key record[1]", "unknown quantity 'peak_load'", "peak_line_load"]
  - case: study_syntax_error
    kind: study
    input: study/syntax_error.yaml
    wrong: "an unclosed flow mapping"
    message: ["line 5", "YAML syntax error"]
  - case: study_combine_out_of_range
    kind: study
    input: study/combine_out_of_range.yaml
    wrong: "compare_combined: [7] of 5 stages"
    message: ["key compare_combined", "expected stage numbers from 1 to 4", "got 7"]
  - case: study_empty
    kind: study
    input: study/empty.yaml
    wrong: "an empty file"
    where: whole file
    message: ["expected a mapping of study keys"]
  - case: fit_bounds_wrong_format
    kind: fit_bounds
    input: fit_bounds/wrong_format.yaml
    wrong: "format version 2"
    message: ["key format", "expected 'pds-fit-bounds/1'", "'pds-fit-bounds/2'"]
  - case: fit_bounds_unknown_coefficient
    kind: fit_bounds
    input: fit_bounds/unknown_coefficient.yaml
    wrong: "CL@11deg"
    message: ["key coefficients.CL@11deg", "unknown coefficient", "CL@10deg"]
  - case: fit_bounds_lower_not_below_upper
    kind: fit_bounds
    input: fit_bounds/lower_not_below_upper.yaml
    wrong: "lower 1.0, upper 0.6"
    message: ["key coefficients.CL@10deg", "expected lower < upper", "lower 1, upper 0.6"]
  - case: fit_bounds_prior_outside_bounds
    kind: fit_bounds
    input: fit_bounds/prior_outside_bounds.yaml
    wrong: "bounds [0.9, 1.2] around the prior 0.78"
    message: ["key coefficients.CL@10deg", "prior value 0.78 lies outside its bounds [0.9, 1.2]"]
  - case: fit_bounds_nothing_to_fit
    kind: fit_bounds
    input: fit_bounds/nothing_to_fit.yaml
    wrong: "neither default, coefficients nor effects"
    where: whole file
    message: ["expected a 'default', 'coefficients' or 'effects' key"]
  - case: fit_bounds_negative_relative
    kind: fit_bounds
    input: fit_bounds/negative_relative.yaml
    wrong: "default.relative -0.3"
    message: ["key default.relative", "expected a number >= 0"]
  - case: fit_bounds_empty
    kind: fit_bounds
    input: fit_bounds/empty.yaml
    wrong: "an empty file"
    where: whole file
    message: ["expected a mapping with keys format, default, coefficients and/or effects"]
  - case: fit_bounds_effect_unknown
    kind: fit_bounds
    input: fit_bounds/effect_unknown.yaml
    wrong: "effect inflation_lagg"
    message: ["key effects[0].id", "unknown effect 'inflation_lagg'", "inflation_lag"]
  - case: fit_bounds_effect_discrete_fitted
    kind: fit_bounds
    input: fit_bounds/effect_discrete_fitted.yaml
    wrong: "the stage of stage_lift_loss under fit"
    message: ["key effects[0].fit.stage", "discrete choice", "hold it under params"]
  - case: fit_bounds_effect_bounds_beyond_its_own
    kind: fit_bounds
    input: fit_bounds/effect_bounds_beyond_its_own.yaml
    wrong: "tau_s lower 0 below the effect's 0.02"
    message: ["key effects[0].fit.tau_s", "beyond the effect's own [0.02, 6]"]
  - case: calibration_second_view_same_domain
    kind: calibration
    input: calibration/second_view_same_domain.yaml
    wrong: "second_view: segmented in a segmented calibration"
    message: ["key second_view", "is the calibration's own domain (segmented)", "a second view must differ"]
  - case: calibration_second_view_wrong_length
    kind: calibration
    input: calibration/second_view_wrong_length.yaml
    wrong: "two second-view gains for three null pairs"
    message: ["key second_view_held_out_pct.inflation_lag", "expected one value per null pair (3)"]
  - case: calibration_second_view_no_shared_candidate
    kind: calibration
    input: calibration/second_view_no_shared_candidate.yaml
    wrong: "the second view judged no candidate the first did"
    message: ["key second_view_held_out_pct", "names no candidate of held_out_pct", "nothing to combine"]
  - case: calibration_unknown_key
    kind: calibration
    input: calibration/unknown_key.yaml
    wrong: "second_views: for second_view:"
    message: ["key second_views", "unknown key", "second_view, second_view_held_out_pct"]
  - case: calibration_too_few_null_pairs
    kind: calibration
    input: calibration/too_few_null_pairs.yaml
    wrong: "two null pairs"
    message: ["key largest_held_out_pct", "needs at least 3 null pairs, got 2"]
  - case: weights_unknown_channel
    kind: weights
    input: weights/unknown_channel.yaml
    wrong: "weights.pitchh"
    message: ["key weights.pitchh", "unknown channel 'pitchh'", "true_parafoil_pitch"]
  - case: weights_negative_weight
    kind: weights
    input: weights/negative_weight.yaml
    wrong: "weights.Vz -1"
    message: ["key weights.Vz", "must be a finite number >= 0"]
  - case: weights_text_for_number
    kind: weights
    input: weights/text_for_number.yaml
    wrong: "weights.Vz heavy"
    message: ["key weights.Vz", "expected a number", "'heavy'"]
  - case: weights_zero_scale
    kind: weights
    input: weights/zero_scale.yaml
    wrong: "scales.Vz 0"
    message: ["key scales.Vz", "expected a scale > 0"]
  - case: weights_unknown_section
    kind: weights
    input: weights/unknown_section.yaml
    wrong: "weight: beside weights:"
    message: ["key weight", "unknown key", "weights, scales"]
  - case: weights_empty
    kind: weights
    input: weights/empty.yaml
    wrong: "an empty file"
    where: whole file
    message: ["expected a map (weights: {...}, scales: {...})"]
  # ---- Sizes, not only signs (issue 14): physical inputs bounded at load, the sample count bounded ----
  - case: scenario_duration_huge
    kind: scenario
    input: scenario/duration_huge.yaml
    wrong: "duration_s: 1.0e30 (the sample count overflows)"
    message: ["key duration_s", "expected 0.001 to 1e+06 s", "got 1e+30"]
  - case: scenario_output_rate_tiny
    kind: scenario
    input: scenario/output_rate_tiny.yaml
    wrong: "output_rate_hz: 1.0e-9 (less than one sample)"
    message: ["key output_rate_hz", "expected 0.001 to 100000 Hz", "got 1e-09"]
  - case: scenario_too_many_samples
    kind: scenario
    input: scenario/too_many_samples.yaml
    wrong: "1e5 s at 1 kHz: 1e8 output samples"
    message: ["key duration_s", "gives 1e+08 output samples", "expected 1 to 1e+07"]
  - case: scenario_mass_huge
    kind: scenario
    input: scenario/mass_huge.yaml
    wrong: "a vehicle of 1e30 kg"
    message: ["key vehicle.mass_kg", "expected 1 to 1e+06 kg", "got 1e+30"]
  - case: scenario_chord_huge
    kind: scenario
    input: scenario/chord_huge.yaml
    wrong: "a chord of 1e300 m"
    message: ["key parafoil.chord_m", "expected 0.01 to 1000 m", "got 1e+300"]
  - case: scenario_altitude_huge
    kind: scenario
    input: scenario/altitude_huge.yaml
    wrong: "a release altitude of 1e308 m"
    message: ["key initial.alt_m", "expected -500 to 100000 m", "got 1e+308"]
  - case: scenario_gravity_huge
    kind: scenario
    input: scenario/gravity_huge.yaml
    wrong: "gravity of 1e10 m/s^2"
    message: ["key gravity_mps2", "expected 1 to 30 m/s^2", "got 1e+10"]
  - case: scenario_rigging_huge
    kind: scenario
    input: scenario/rigging_huge.yaml
    wrong: "a rigging angle of 1e6 deg"
    message: ["key parafoil.rigging_angle_deg", "expected -90 to 90 deg", "got 1e+06"]
  - case: scenario_number_underflow
    kind: scenario
    input: scenario/number_underflow.yaml
    wrong: "1e-400, too small for a double"
    message: ["key initial.pitch_deg", "number out of range", "'1e-400'"]
  - case: study_duration_huge
    kind: study
    input: study/duration_huge.yaml
    wrong: "duration_s: 1.0e30"
    message: ["key duration_s", "expected 0.001 to 1e+06 s", "got 1e+30"]
  - case: study_output_rate_tiny
    kind: study
    input: study/output_rate_tiny.yaml
    wrong: "output_rate_hz: 1.0e-9"
    message: ["key output_rate_hz", "expected 0.001 to 100000 Hz", "got 1e-09"]
  - case: study_too_many_samples
    kind: study
    input: study/too_many_samples.yaml
    wrong: "1e5 s at 1 kHz: 1e8 output samples per run"
    message: ["key duration_s", "gives 1e+08 output samples", "expected 1 to 1e+07"]
  - case: study_mass_huge
    kind: study
    input: study/mass_huge.yaml
    wrong: "a grid value of 1e30 kg"
    message: ["key grid.vehicle.mass_kg.values[1]", "must lie in [1, 1000000]", "got 1e+30"]
  - case: yaml_key_typo
    kind: record_yaml
    input: record/yaml_key_typo
    names: record/yaml_key_typo.yaml
    wrong: "gravty_mps2, a typo that fell back to the default gravity"
    message: ["key gravty_mps2", "unknown key", "gravity_mps2", "line 4"]
  - case: yaml_stage_key_typo
    kind: record_yaml
    input: record/yaml_stage_key_typo
    names: record/yaml_stage_key_typo.yaml
    wrong: "inflate: for inflate_s in a stage"
    message: ["key stages[1].inflate", "unknown key", "inflate_s"]
  - case: yaml_mass_huge
    kind: record_yaml
    input: record/yaml_mass_huge
    names: record/yaml_mass_huge.yaml
    wrong: "a vehicle of 1e30 kg"
    message: ["key vehicle.mass_kg", "expected 1 to 1e+06 kg", "got 1e+30", "line 5"]
  - case: yaml_chord_huge
    kind: record_yaml
    input: record/yaml_chord_huge
    names: record/yaml_chord_huge.yaml
    wrong: "a chord of 1e300 m"
    message: ["key parafoil.chord_m", "expected 0.01 to 1000 m", "got 1e+300"]
  - case: yaml_gravity_huge
    kind: record_yaml
    input: record/yaml_gravity_huge
    names: record/yaml_gravity_huge.yaml
    wrong: "gravity of 1e10 m/s^2"
    message: ["key gravity_mps2", "expected 1 to 30 m/s^2", "got 1e+10"]
  - case: yaml_rigging_huge
    kind: record_yaml
    input: record/yaml_rigging_huge
    names: record/yaml_rigging_huge.yaml
    wrong: "a rigging angle of 1e6 deg (it used to settle at 168.9 deg)"
    message: ["key parafoil.rigging_angle_deg", "between -90 and 90", "'1.0e6'"]
  - case: yaml_number_underflow
    kind: record_yaml
    input: record/yaml_number_underflow
    names: record/yaml_number_underflow.yaml
    wrong: "1e-400, too small for a double"
    message: ["key parafoil.span_m", "number out of range", "'1e-400'"]
  - case: csv_number_underflow
    kind: record_csv
    input: record/csv_number_underflow
    names: record/csv_number_underflow.csv
    wrong: "1e-400 in a field, too small for a double"
    message: ["line 4", "vel_n_mps", "number out of range", "'1e-400'"]
  - case: csv_altitude_huge
    kind: record_csv
    input: record/csv_altitude_huge
    names: record/csv_altitude_huge.csv
    wrong: "an altitude of 1e308 m"
    message: ["line 5", "alt_m", "expected -500 to 100000 m", "got 1e+308"]
  - case: csv_nul_byte
    kind: record_csv
    input: record/csv_nul_byte
    names: record/csv_nul_byte.csv
    wrong: "a NUL byte inside a field (it used to cut the message)"
    message: ["line 4", "vel_n_mps", "'10\\x001'"]
  # ---- Records the reader takes whose fault shows when a flight is simulated from them ----
  - case: flight_table_not_covering
    kind: record_flight
    input: record/flight_table_not_covering
    names: record/flight_table_not_covering.yaml
    wrong: "a density table of 0 to 1000 m for a flight near 3000 m (it was held at its end value)"
    message: ["key atmosphere.table.alt_m", "covers 0 to 1000 m", "goes from 2997.6 to 3000 m"]
  - case: flight_huge_gap
    kind: record_flight
    input: record/flight_huge_gap
    names: record/flight_huge_gap.csv
    wrong: "one gap of 10^6 s between samples (it ended in std::bad_alloc)"
    where: whole file
    message: ["runs 1e+06 s after release_time_s", "expected 1 to 1e+07"]
  - case: flight_release_before_record
    kind: record_flight
    input: record/flight_release_before_record
    names: record/flight_release_before_record.yaml
    wrong: "release_time_s before the first sample"
    message: ["key release_time_s", "outside the record's time range"]
  - case: flight_release_at_last_sample
    kind: record_flight
    input: record/flight_release_at_last_sample
    names: record/flight_release_at_last_sample.yaml
    wrong: "release_time_s at the last sample"
    message: ["key release_time_s", "0.06 s"]
  # ---- Command lines: NaN and inf never pass, counts are bounded, names are checked ----
  - case: cli_alpha_bin_nan
    kind: cli
    tool: pds_compare
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--alpha-bin-deg", "nan"]
    names: "--alpha-bin-deg"
    wrong: "--alpha-bin-deg nan"
    message: ["expected a finite number from 0.01 to 90 deg", "'nan'"]
  - case: cli_alpha_bin_tiny
    kind: cli
    tool: pds_compare
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--alpha-bin-deg", "1e-300"]
    names: "--alpha-bin-deg"
    wrong: "--alpha-bin-deg 1e-300 (it took 2 GB and ended in std::bad_alloc)"
    message: ["expected a number from 0.01 to 90 deg", "'1e-300'"]
  - case: cli_window_inf
    kind: cli
    tool: pds_compare
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--window-s", "inf"]
    names: "--window-s"
    wrong: "--window-s inf"
    message: ["expected a finite number above 0 to 1e+06 s", "'inf'"]
  - case: cli_weight_trailing_text
    kind: cli
    tool: pds_compare
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--weight", "Vz=1.5abc"]
    names: "--weight"
    wrong: "--weight Vz=1.5abc (read as 1.5)"
    message: ["expected a finite number after '='", "'Vz=1.5abc'"]
  - case: cli_noise_scale_nan
    kind: cli
    tool: pds_sim
    args: ["{model}", "--out", "{out}", "--noise-seed", "1", "--noise-scale", "nan"]
    names: "--noise-scale"
    wrong: "--noise-scale nan (it wrote a record of nothing but time_s)"
    message: ["expected a finite number from 0 to 1e+06", "'nan'"]
  - case: cli_fit_judge_without_effects
    kind: cli
    tool: pds_fit
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-plots", "--judge"]
    names: "--judge"
    wrong: "--judge with no bounds file: nothing to judge"
    message: ["judges the bounds file's effects, and it names none"]
  - case: cli_fit_threads_negative
    kind: cli
    tool: pds_fit
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-plots", "--threads", "-5"]
    names: "--threads"
    wrong: "--threads -5"
    message: ["expected a whole number from 0 to 4096", "'-5'"]
  - case: cli_diagnose_threads_negative
    kind: cli
    tool: pds_diagnose
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-plots", "--threads", "-5"]
    names: "--threads"
    wrong: "--threads -5"
    message: ["expected a whole number from 0 to 4096", "'-5'"]
  - case: cli_fit_max_iterations_negative
    kind: cli
    tool: pds_fit
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-plots", "--max-iterations", "-3"]
    names: "--max-iterations"
    wrong: "--max-iterations -3"
    message: ["expected a whole number from 1 to 1000000", "'-3'"]
  - case: cli_diagnose_max_iterations_negative
    kind: cli
    tool: pds_diagnose
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-plots", "--max-iterations", "-3"]
    names: "--max-iterations"
    wrong: "--max-iterations -3"
    message: ["expected a whole number from 1 to 1000000", "'-3'"]
  - case: cli_unknown_effect
    kind: cli
    tool: pds_diagnose
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-plots", "--effects", "no_such_effect"]
    names: "--effects"
    wrong: "--effects no_such_effect (it ran 0 candidates and said unexplained)"
    message: ["no_such_effect", "inflation_lag"]
  - case: cli_fit_same_flight_twice
    kind: cli
    tool: pds_fit
    args: ["--model", "{model}", "--flight", "{flight}", "--flight", "{flight}.csv", "--out", "{out}", "--no-plots"]
    names: "--flight"
    wrong: "the same flight given twice, as its stem and as NAME.csv"
    message: ["the same drop record as --flight", "give each flight once"]
  - case: cli_diagnose_same_flight_twice
    kind: cli
    tool: pds_diagnose
    args: ["--model", "{model}", "--flight", "{flight}.yaml", "--flight", "{flight}", "--out", "{out}", "--no-plots"]
    names: "--flight"
    wrong: "the same flight given twice, as NAME.yaml and as its stem"
    message: ["the same drop record as --flight", "give each flight once"]
  # ---- Usage errors exit 2 in every tool: an unknown flag, a missing option ----
  - case: cli_unknown_flag_sim
    kind: cli
    tool: pds_sim
    args: ["{model}", "--out", "{out}", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_unknown_flag_compare
    kind: cli
    tool: pds_compare
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_unknown_flag_fit
    kind: cli
    tool: pds_fit
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_unknown_flag_diagnose
    kind: cli
    tool: pds_diagnose
    args: ["--model", "{model}", "--flight", "{flight}", "--out", "{out}", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_unknown_flag_sweep
    kind: cli
    tool: pds_sweep
    args: ["--model", "{model}", "--study", "{study}", "--out", "{out}", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_unknown_flag_record_to_bag
    kind: cli
    tool: pds_record_to_bag
    args: ["{flight}", "{out}/flight.bag", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_unknown_flag_bag_to_record
    kind: cli
    tool: pds_bag_to_record
    args: ["{out}/flight.bag", "--out", "{out}", "--no-such-option"]
    names: "--no-such-option"
    wrong: "an unknown flag"
    message: ["not expected", "--no-such-option"]
  - case: cli_sweep_missing_study
    kind: cli
    tool: pds_sweep
    args: ["--model", "{model}", "--out", "{out}"]
    names: "--study"
    wrong: "no --study"
    message: ["--study is required"]
  - case: cli_sweep_threads_negative
    kind: cli
    tool: pds_sweep
    args: ["--model", "{model}", "--study", "{study}", "--out", "{out}", "--threads", "-1"]
    names: "--threads"
    wrong: "--threads -1"
    message: ["expected a whole number from 0 to 4096", "'-1'"]
  - case: cli_sim_model_twice
    kind: cli
    tool: pds_sim
    args: ["{model}", "--model", "{model}", "--out", "{out}"]
    names: "--model"
    wrong: "the scenario given twice, as the first argument and as --model"
    message: ["--model", "received 2"]
