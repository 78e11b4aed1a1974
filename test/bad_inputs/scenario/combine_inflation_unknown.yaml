# A rule for the merged stage's inflation time that does not exist.
base: ../../../config/v132.yaml
staging:
  combine: [1]
  combine_inflation: instant
