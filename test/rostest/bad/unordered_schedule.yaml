# Broken on purpose: stage 3 starts before stage 2.
format: pds-scenario/1
base: ../../../config/p3d5_like.yaml
name: unordered_schedule
staging:
  stages:
    - {start_s: 104.00, area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 112.86, area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 108.11, area_m2: 279.4, inflate_s: 3.03}
