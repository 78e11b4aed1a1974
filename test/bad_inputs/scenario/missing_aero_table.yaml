# An aero table file that does not exist.
base: ../../../config/v132.yaml
aero:
  table: no_such_table.yaml
