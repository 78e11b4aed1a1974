# short_p3d5 with stages 2 and 3 combined into one (starts at 108.11 s, reaches 279.4 m^2 in
# 4.95 s, stage 2's fill distance per diameter grown): the schedule has four stages and fires four events.
format: pds-scenario/1
base: short_p3d5.yaml
name: combined_stages
staging:
  combine: [2]
