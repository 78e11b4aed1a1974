# Stage 3 smaller than stage 2 (areas must grow).
base: ../../../config/v132.yaml
staging:
  stages:
    - {start_s: 0.00,  area_m2: 91.4,  inflate_s: 3.09}
    - {start_s: 4.11,  area_m2: 177.8, inflate_s: 2.61}
    - {start_s: 8.86,  area_m2: 150.0, inflate_s: 3.03}
    - {start_s: 15.22, area_m2: 396.2, inflate_s: 3.16}
    - {start_s: 20.77, area_m2: 508.0, inflate_s: 3.12}
