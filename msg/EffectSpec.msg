# An effect switched on in the scenario: its registered identifier and parameters.
string id
string[] param_names
float64[] param_values
