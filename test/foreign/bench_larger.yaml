# The mismatch bench's four missed effects made larger (doc/foreign_bench.md, "The misses made
# larger"): each at sizes up to about the largest at which the foreign pair keeps its high trim
# (pds_foreign_drop --scan, initial pitch -30 to 12 deg, the four stagings below). The Lissaman-Brown
# apparent mass has none: from 0.6 x its normal term, bench 0.5, every high drop settles low.
# Same drops and seeds as bench.yaml (but the damping of 24's high drop); no comparable values.
# Run: FOREIGN_BENCH_MANIFEST=test/foreign/bench_larger.yaml FOREIGN_BENCH_DOMAINS=segmented \
#        FOREIGN_BENCH_NO_COMPARE=1 FOREIGN_BENCH_ARGS="--max-rounds 1" scripts/run_foreign_bench.sh OUT
format: pds-foreign-bench/1
duration_s: 120.0
rate_hz: 50.0
stagings:
  v132:    # config/v132.yaml's staging
    - {start_s: 0.00,  area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 4.11,  area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 8.86,  area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 15.22, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 20.77, area_m2: 508.0, inflate_s: 3.12}
  p3d3:    # the P3D3-like staging: smaller, faster stage 1
    - {start_s: 0.00,  area_m2: 76.2,  inflate_s: 1.63}
    - {start_s: 4.15,  area_m2: 152.4, inflate_s: 1.31}
    - {start_s: 8.78,  area_m2: 254.0, inflate_s: 2.18}
    - {start_s: 15.14, area_m2: 381.0, inflate_s: 2.03}
    - {start_s: 20.85, area_m2: 508.0, inflate_s: 2.57}
  late2:   # v132's areas and fill times, stage 2 and later stages later
    - {start_s: 0.00,  area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 7.50,  area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 12.50, area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 18.50, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 24.00, area_m2: 508.0, inflate_s: 3.12}
  early2:  # stage 2 right after stage 1's fill
    - {start_s: 0.00,  area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 3.20,  area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 7.50,  area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 14.00, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 20.00, area_m2: 508.0, inflate_s: 3.12}
cases:
  - id: yaw_vehicle_drag_x4    # 70 deg initial line twist, 6 s period, 15 s decay; cross-flow drag ratio 4 (bench: 3; from 4.5 the high drop settles low with v132's staging, from 6 with any)
    expect: [yaw_vehicle_drag]
    effects: {line_twist_deg: 70.0, twist_period_s: 6.0, twist_decay_s: 15.0, side_drag_ratio: 4.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1507}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1508}
  - id: wind_estimate_error_x8    # recorded wind 8 m/s off along the azimuth above 70 deg vehicle alpha (bench: 4)
    expect: [wind_estimate_error]
    effects: {fads_wind_bias_mps: 8.0, fads_alpha_deg: 70.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1513}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1514}
  - id: wind_estimate_error_x16    # recorded wind 16 m/s off along the azimuth above 70 deg vehicle alpha (bench: 4)
    expect: [wind_estimate_error]
    effects: {fads_wind_bias_mps: 16.0, fads_alpha_deg: 70.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1513}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1514}
  - id: wind_estimate_error_x32    # recorded wind 32 m/s off along the azimuth above 70 deg vehicle alpha (bench: 4)
    expect: [wind_estimate_error]
    effects: {fads_wind_bias_mps: 32.0, fads_alpha_deg: 70.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1513}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1514}
  - id: pitch_damping_x4    # extra canopy moment -4 rho S c^3 |q| q (bench: 2)
    expect: [pitch_damping]
    effects: {rotational_damping: 4.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1515}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1516}
  - id: pitch_damping_x8    # extra canopy moment -8 rho S c^3 |q| q (bench: 2)
    expect: [pitch_damping]
    effects: {rotational_damping: 8.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1515}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1516}
  - id: pitch_damping_x16    # extra canopy moment -16 rho S c^3 |q| q (bench: 2)
    expect: [pitch_damping]
    effects: {rotational_damping: 16.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1515}
      - {trim: high, initial_pitch_deg: -21.0, staging: v132, seed: 1516}
  - id: pitch_damping_x24    # -24 rho S c^3 |q| q: with v132's staging the high drop settles low, with P3D3's from -27 deg it is high; from 32 no staging keeps it
    expect: [pitch_damping]
    effects: {rotational_damping: 24.0}
    comparable: {}
    drops:
      - {trim: low, initial_pitch_deg: 0.0, staging: v132, seed: 1515}
      - {trim: high, initial_pitch_deg: -27.0, staging: p3d3, seed: 1516}
