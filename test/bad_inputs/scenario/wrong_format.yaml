# A scenario of a format version that does not exist.
base: ../../../config/v132.yaml
format: pds-scenario/2
