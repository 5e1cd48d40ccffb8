# Each broken case file and the located messages `jetgroove check` must print for it
# (each entry is prefixed with "tests/config_errors/<file>:" when compared).
unknown_key.yaml: ['11:1: turbo: unknown key (valid keys: case, nozzle, fluid']
misspelt_key.yaml: ['4:3: nozzle.diamter: unknown key; did you mean "diameter"?',
                    '4:3: nozzle.diameter: missing required key']
wrong_type.yaml: ['9:12: fluid.density: expected a positive number [kg/m3], got "heavy"']
missing_required.yaml: ['4:3: nozzle.bore_length: missing required key (length of the straight bore; unit m)']
bad_units.yaml: ['6:21: nozzle.chamber_pressure: unknown unit "MPaa" (expected one of: GPa, MPa, Pa, bar, kPa)']
duplicate_key.yaml: ['8:3: nozzle.back_pressure: duplicate key (first given at line 7)']
malformed_yaml.yaml: ['5:14: (yaml syntax): malformed YAML: end of sequence flow not found']
empty_file.yaml: ['1:1: (top level): the file is empty']
nested_unknown_key.yaml: ['11:3: fluid.colour: unknown key (valid keys: density, viscosity)']
out_of_range.yaml: ['7:18: nozzle.back_pressure: expected a non-negative number [Pa], got "-5 MPa"']
wrong_unit_dimension.yaml: ['4:13: nozzle.diameter: unit "MPa" is not a unit of [m]']
not_a_mapping.yaml: ['8:8: fluid: expected a mapping']
pc_below_pb.yaml: ['6:21: nozzle.chamber_pressure: must exceed back_pressure']
