# A duration of 1e30 s: the sample count overflows.
base: ../../../config/v132.yaml
duration_s: 1.0e30
