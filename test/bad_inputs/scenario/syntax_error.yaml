# A tab in the indentation: not valid YAML.
base: ../../../config/v132.yaml
vehicle:
	mass_kg: 7250.0
