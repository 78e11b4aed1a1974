# p3d5_like cut to 5 s: enough for the frame tree.
format: pds-scenario/1
base: ../../../config/p3d5_like.yaml
name: tf_p3d5
duration_s: 5.0
