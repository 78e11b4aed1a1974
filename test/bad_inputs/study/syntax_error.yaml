# An unclosed flow mapping: not valid YAML.
format: pds-study/1
grid:
  initial.pitch_deg: {from: -5, to: 5, steps: 3
record: [trim]
