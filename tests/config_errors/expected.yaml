# Each broken case file and the located messages `jetgroove check` must print for it
# (each entry is prefixed with "tests/config_errors/<file>:" when compared). The files are the
# CI case tests/pipelines/tiny/case.yaml with one defect each.
unknown_key.yaml: ['49:1: turbo: unknown key (valid keys: case, nozzle, fluid, cfd, coupling, fdem)']
misspelt_key.yaml: ['5:3: nozzle.diamter: unknown key; did you mean "diameter"?',
                    '5:3: nozzle.diameter: missing required key (nozzle exit diameter d; unit m)']
wrong_type.yaml: ['11:12: fluid.density: expected a positive number [kg/m3], got "heavy"']
negative_modulus.yaml: ['32:21: fdem.material.youngs_modulus: expected a positive number [Pa], got "-67.3 GPa"']
missing_required.yaml: ['5:3: nozzle.bore_length: missing required key (length of the straight bore; unit m)']
bad_units.yaml: ['7:21: nozzle.chamber_pressure: unknown unit "MPaa" (expected one of: GPa, MPa, Pa, bar, kPa)']
duplicate_key.yaml: ['9:3: nozzle.back_pressure: duplicate key (first given at line 8)']
malformed_yaml.yaml: ['6:14: (yaml syntax): malformed YAML: end of sequence flow not found']
empty_file.yaml: ['1:1: (top level): the file is empty']
nested_unknown_key.yaml: ['34:5: fdem.material.colour: unknown key (valid keys: density, youngs_modulus, poisson_ratio, damping_ratio)']
out_of_range.yaml: ['33:20: fdem.material.poisson_ratio: expected a number in (-1, 0.5), got "0.7"']
wrong_list_length.yaml: ['28:13: fdem.mesh.domain: expected a list of exactly 6 values, got 4']
wrong_unit_dimension.yaml: ['5:13: nozzle.diameter: unit "MPa" is not a unit of [m]']
not_a_mapping.yaml: ['10:8: fluid: expected a mapping']
pc_below_pb.yaml: ['7:21: nozzle.chamber_pressure: must exceed back_pressure']
unknown_choice.yaml: ['20:10: coupling.shape: unknown value "quadratc_force" (expected one of: quadratic, quadratic_force, gaussian, super_gaussian); did you mean "quadratic_force"?']
