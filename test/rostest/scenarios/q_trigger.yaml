# short_p3d5 with stage 4 fired on dynamic pressure: no earlier than 119.22 s, at the first
# evaluation where q_pa <= 250 Pa (about 120.5 s in this drop).
format: pds-scenario/1
base: short_p3d5.yaml
name: q_trigger
staging:
  stages:
    - {start_s: 104.00, area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 108.11, area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 112.86, area_m2: 279.4, inflate_s: 3.03}
    - {start_s: 119.22, area_m2: 396.2, inflate_s: 3.16, trigger: {dynamic_pressure_below_pa: 250.0}}
    - {start_s: 124.77, area_m2: 508.0, inflate_s: 3.12}
