# Stage 2 starts while stage 1 is still inflating.
base: ../../../config/v132.yaml
staging:
  stages:
    - {start_s: 0.00,  area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 2.00,  area_m2: 177.8, inflate_s: 2.61}
