# The bad-input catalogue: file (relative to tests/bad_inputs/) -> the reader it is fed to, the
# typed error it must throw, the place the message must name right after "<path>:" (line:col,
# HDF5 object, or "" for a whole-file problem) and fragments naming the problem.
# Checked by tests/reliability/bad_inputs_test.cpp (docs/reliability.md). An entry with
# `known_defect` documents a reader defect reported to the reader's owner: the test still compares
# the full expectation and skips (printing the note) while it fails; `crashes: true` skips
# without running the input.

# ---- case YAML: pipelines::load_case (and `jetgroove check`, exit status 1); each file is
# cases/demo/case.yaml with one defect
case/case_missing_description.yaml:
  {reader: case, error: ConfigError, at: "3:3", expect: ['case.description: missing required key']}
case/cfd_bool_not_bool.yaml:
  {reader: case, error: ConfigError, at: "19:24", expect: ['cfd.require_convergence: expected true or false, got "maybe"']}
case/cfd_import_without_file.yaml:
  {reader: case, error: ConfigError, at: "16:11", expect: ['cfd.source: source: import needs cfd.import_file']}
case/cfd_iterations_not_integer.yaml:
  {reader: case, error: ConfigError, at: "19:15", expect: ['cfd.iterations: expected an integer >= 1, got "3000.5"']}
case/cfd_radial_growth_out_of_range.yaml:
  {reader: case, error: ConfigError, at: "18:40", expect: ['cfd.mesh.radial_growth: expected a number in [1, 1.5], got "2.0"']}
case/cfd_relaxation_zero.yaml:
  {reader: case, error: ConfigError, at: "19:19", expect: ['cfd.relaxation.p: expected a number in (0, 1], got "0"']}
case/cfd_standoffs_decreasing.yaml:
  {reader: case, error: ConfigError, at: "17:14", expect: ['cfd.standoffs: standoffs must be strictly increasing: 0.003 m follows 0.006 m']}
case/cfd_unknown_turbulence_model.yaml:
  {reader: case, error: ConfigError, at: "19:21", expect: ['cfd.turbulence_model: unknown value "kEpsilon"']}
case/coupling_line_without_speed.yaml:
  {reader: case, error: ConfigError, at: "23:16", expect: ['coupling.path.kind: path kind line needs the key ''speed''']}
case/coupling_missing_path.yaml:
  {reader: case, error: ConfigError, at: "21:3", expect: ['coupling.path: missing required key']}
case/coupling_negative_ramp.yaml:
  {reader: case, error: ConfigError, at: "23:16", expect: ['coupling.time.ramp: expected a non-negative number [s], got "-1 ms"']}
case/coupling_start_wrong_length.yaml:
  {reader: case, error: ConfigError, at: "23:30", expect: ['coupling.path.start: expected a list of exactly 2 values, got 1']}
case/coupling_unknown_shape.yaml:
  {reader: case, error: ConfigError, at: "22:10", expect: ['coupling.shape: unknown value "lorentzian"']}
case/coupling_unknown_unit.yaml:
  {reader: case, error: ConfigError, at: "21:13", expect: ['coupling.standoff: unknown unit "furlongs"']}
case/fdem_confinement_wrong_length.yaml:
  {reader: case, error: ConfigError, at: "50:18", expect: ['fdem.loads.confinement: expected a list of exactly 3 values, got 2']}
case/fdem_missing_end_time.yaml:
  {reader: case, error: ConfigError, at: "43:9", expect: ['fdem.time.end_time: missing required key']}
case/fdem_poisson_out_of_range.yaml:
  {reader: case, error: ConfigError, at: "36:20", expect: ['fdem.material.poisson_ratio: expected a number in (-1, 0.5), got "0.6"']}
case/fdem_unknown_face.yaml:
  {reader: case, error: ConfigError, at: "49:16", expect: ['fdem.loads.constraints[0].faces: unknown value "bottom"']}
case/fdem_unknown_output_field.yaml:
  {reader: case, error: ConfigError, at: "53:13", expect: ['fdem.output.fields', 'unknown output field "strain"', 'valid fields: displacement, velocity']}
case/fluid_density_is_list.yaml:
  {reader: case, error: ConfigError, at: "12:12", expect: ['fluid.density: expected a positive number [kg/m3], got a list']}
case/tab_indentation.yaml:
  {reader: case, error: ConfigError, at: "13:1", expect: ['(yaml syntax): malformed YAML: illegal tab when looking for indentation']}

# ---- material library: fdem::load_material_library
material/cohesion_below_tensile.yaml:
  {reader: material, error: ConfigError, at: "10:17", expect: ["minerals[0].joint.cohesion: cohesion 10000000 Pa must exceed tensile_strength x tan_phi"]}
material/composition_unknown_mineral.yaml:
  {reader: material, error: ConfigError, at: "113:14", expect: ["composition[2].mineral", 'unknown mineral "hornblende"']}
material/duplicate_pair.yaml:
  {reader: material, error: ConfigError, at: "79:15", expect: ["pairs[2]", "pair [feldspar, quartz] is given twice"]}
material/fractions_not_one.yaml:
  {reader: material, error: ConfigError, at: "103:3", expect: ["composition", "volume fractions must sum to 1, they sum to 0.95"]}
material/grain_sizes_out_of_order.yaml:
  {reader: material, error: ConfigError, at: "105:16", expect: ["composition[0].mean_size", "expected min_size < mean_size < max_size"]}
material/microcrack_stronger.yaml:
  {reader: material, error: ConfigError, at: "16:17", expect: ["minerals[0].microcrack.cohesion: a microcrack (flaw) row must not be stronger than its parent row"]}
material/missing_macro.yaml:
  {reader: material, error: ConfigError, at: "1:1", expect: ["macro: missing required key"]}
material/missing_pair_row.yaml:
  {reader: material, error: ConfigError, at: "53:3", expect: ["pairs", "missing grain-boundary row for the pair [feldspar, biotite]"]}
material/negative_density.yaml:
  {reader: material, error: ConfigError, at: "5:14", expect: ['minerals[0].density: expected a positive number [kg/m3], got "-2650 kg/m3"']}
material/poisson_ratio_half.yaml:
  {reader: material, error: ConfigError, at: "7:20", expect: ['minerals[0].poisson_ratio: expected a number in [0, 0.5), got "0.5"']}
material/unknown_pair_mineral.yaml:
  {reader: material, error: ConfigError, at: "66:15", expect: ['pairs[1].minerals: unknown mineral "mica"']}
material/youngs_modulus_wrong_unit.yaml:
  {reader: material, error: ConfigError, at: "6:21", expect: ["minerals[0].youngs_modulus", 'unit "kg/m3" is not a unit of [Pa]']}

# ---- profile CSV: cfd::import_profiles (read_profile_csv, then validate_profiles)
profile_csv/bad_standoff_comment.csv:
  {reader: profile_import, error: IoError, at: "1", expect: ["standoff comment", "furlongs"]}
profile_csv/column_twice.csv:
  {reader: profile_import, error: IoError, at: "1:20", expect: ["column 'r' appears twice"]}
profile_csv/empty_file.csv:
  {reader: profile_import, error: IoError, at: "", expect: ["empty file: expected a header such as 'standoff [m],r [m],p [Pa]'"]}
profile_csv/header_only.csv:
  {reader: profile_import, error: IoError, at: "", expect: ["no data rows after the header"]}
profile_csv/infinite_pressure.csv:
  {reader: profile_import, error: IoError, at: "2:9", expect: ["column 'p': value \"inf\" is not finite"]}
profile_csv/missing_unit.csv:
  {reader: profile_import, error: IoError, at: "1:14", expect: ["column 'r': unit missing, expected 'r [m]'"]}
profile_csv/negative_radius.csv:
  {reader: profile_import, error: IoError, at: "2:7", expect: ["column 'r': radius -0.0005 m is negative"]}
profile_csv/no_standoff.csv:
  {reader: profile_import, error: IoError, at: "1", expect: ["no 'standoff' column and no '# standoff: <length>' comment"]}
profile_csv/non_numeric_cell.csv:
  {reader: profile_import, error: IoError, at: "3:14", expect: ["column 'p': expected a number, got \"high\""]}
profile_csv/p_and_dp.csv:
  {reader: profile_import, error: IoError, at: "1", expect: ["give either 'p' or 'dp', not both"]}
profile_csv/radius_decreasing.csv:
  {reader: profile_import, error: IoError, at: "4", expect: ["r = 0.0005 m is smaller than r = 0.001 m on line 3"]}
profile_csv/single_point.csv:
  {reader: profile_import, error: IoError, at: "", expect: ["standoff 0.003 m has 1 point(s), needs at least 2"]}
profile_csv/standoff_block_repeated.csv:
  {reader: profile_import, error: IoError, at: "6", expect: ["standoff 0.003 m appears again (first block at line 2)"]}
profile_csv/truncated_line.csv:
  {reader: profile_import, error: IoError, at: "3:7", expect: ["expected 3 fields, got 2 (truncated line?)"]}
profile_csv/unknown_column.csv:
  {reader: profile_import, error: IoError, at: "1:14", expect: ["unknown column 'radius'"]}
profile_csv/whitespace_separated.csv:
  {reader: profile_import, error: IoError, at: "1:1", expect: ["unknown column 'profile data'"]}
profile_csv/wrong_unit.csv:
  {reader: profile_import, error: IoError, at: "1:20", expect: ["column 'p': unit 'mm' is not a unit of Pa"]}

# ---- OpenFOAM raw surface: cfd::import_profiles (read_profile_raw)
profile_raw/count_mismatch.raw:
  {reader: profile_import, error: IoError, at: "", expect: ["header declares 3 faces but the file has 2 rows"]}
profile_raw/empty_file.raw:
  {reader: profile_import, error: IoError, at: "1", expect: ["empty file or no \"# x y z ...\" header"]}
profile_raw/nan_value.raw:
  {reader: profile_import, error: IoError, at: "4:16", expect: ["value \"nan\" is not finite"]}
profile_raw/no_header.raw:
  {reader: profile_import, error: IoError, at: "1:1", expect: ["data before the column header"]}
profile_raw/not_a_plane.raw:
  {reader: profile_import, error: IoError, at: "", expect: ["face centres span x = 0.003 .. 0.006 m"]}
profile_raw/too_few_values.raw:
  {reader: profile_import, error: IoError, at: "4:14", expect: ["expected 4 values (1 of field p after x y z), got 3"]}
profile_raw/trailing_garbage.raw:
  {reader: profile_import, error: IoError, at: "4:16", expect: ["expected a number, got \"5e4z\""]}
profile_raw/vector_field.raw:
  {reader: profile_import, error: IoError, at: "", expect: ["expected a scalar pressure field (# x y z p), got 3 components"]}

# ---- VTK XML PolyData: cfd::import_profiles (read_profile_vtp)
profile_vtp/binary_format.vtp:
  {reader: profile_import, error: IoError, at: "6:1", expect: ["DataArray 'p' has format=\"binary\"; only ascii is read"]}
profile_vtp/no_p_array.vtp:
  {reader: profile_import, error: IoError, at: "4:1", expect: ["Piece without PointData array 'p' [Pa]"]}
profile_vtp/non_numeric_value.vtp:
  {reader: profile_import, error: IoError, at: "6:1", expect: ["DataArray 'p': expected finite numbers, got \"abc\""]}
profile_vtp/not_polydata.vtp:
  {reader: profile_import, error: IoError, at: "1:1", expect: ["not a VTK XML PolyData file"]}
profile_vtp/point_count_mismatch.vtp:
  {reader: profile_import, error: IoError, at: "4:1", expect: ["NumberOfPoints=3 but Points has 2 and p has 2 values"]}
profile_vtp/points_off_plane.vtp:
  {reader: profile_import, error: IoError, at: "11:1", expect: ["point 1 has x = 0.006 m, expected all on the target plane x = 0.003 m"]}
profile_vtp/radii_decreasing.vtp:
  {reader: profile_import, error: IoError, at: "11:1", expect: ["point 1: r = 0 m is not greater than r = 0.001 m"]}
profile_vtp/truncated.vtp:
  {reader: profile_import, error: IoError, at: "", expect: ["no </VTKFile> (truncated file?)"]}

# ---- pressure_profiles.h5: cfd::read_profiles (files written by tests/reliability/make_h5_bad_inputs.cpp)
profiles_h5/future_version.h5:
  {reader: profiles_h5, error: IoError, at: "/", expect: ["schema_version 2 is not supported (expected 1)"]}
profiles_h5/group_gap.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles", expect: ["expected groups s_000 .. s_1 without gaps, 's_001' is missing"]}
profiles_h5/missing_force.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles/s_000", expect: ["missing attribute 'force'"]}
profiles_h5/missing_profiles_group.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles", expect: ["missing group"]}
profiles_h5/missing_r.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles/s_000", expect: ["missing dataset 'r'"]}
profiles_h5/nan_pressure.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles/s_000", expect: ["p[2] = nan Pa is not finite"]}
profiles_h5/not_hdf5.h5:
  {reader: profiles_h5, error: IoError, at: "", expect: ["not an HDF5 file"]}
profiles_h5/radii_not_increasing.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles/s_001", expect: ["r[2] = 0.00025 m is not greater than r[1] = 0.0005 m"]}
profiles_h5/standoffs_not_increasing.h5:
  {reader: profiles_h5, error: IoError, at: "/profiles", expect: ["profile 1 (standoff 0.003 m): standoff 0.003 m is not greater than the previous one"]}
profiles_h5/truncated.h5:
  {reader: profiles_h5, error: IoError, at: "", expect: ["not an HDF5 file"]}
profiles_h5/wrong_schema.h5:
  {reader: profiles_h5, error: IoError, at: "/", expect: ["schema is 'jetgroove.boundary_table', expected 'jetgroove.pressure_profiles'"]}

# ---- boundary_table.h5: coupling::JetLoad::open (read_boundary_table + validate)
boundary_table/dp_shape_mismatch.h5:
  {reader: boundary_table, error: IoError, at: "/grid/dp", expect: ["expected shape [2, 3]", "got [2, 4]"]}
boundary_table/empty_file.h5:
  {reader: boundary_table, error: IoError, at: "", expect: ["not an HDF5 file"]}
boundary_table/fit_length_mismatch.h5:
  {reader: boundary_table, error: IoError, at: "/fit", expect: ["must have the same length, got 2, 1, 2, 2"]}
boundary_table/future_version.h5:
  {reader: boundary_table, error: IoError, at: "/", expect: ["schema_version 9 is not supported"]}
boundary_table/missing_grid.h5:
  {reader: boundary_table, error: IoError, at: "/grid", expect: ["missing group"]}
boundary_table/missing_t_ramp.h5:
  {reader: boundary_table, error: IoError, at: "/time", expect: ["missing attribute 't_ramp'"]}
boundary_table/nan_dp.h5:
  {reader: boundary_table, error: IoError, at: "/grid/dp", expect: ["non-finite value nan at [s index 1, r index 1]"]}
boundary_table/negative_nozzle_height.h5:
  {reader: boundary_table, error: IoError, at: " / attribute nozzle_height", expect: ["must be > 0 [m], got -0.003"]}
boundary_table/r_rank2.h5:
  {reader: boundary_table, error: IoError, at: "/grid/r", expect: ["expected a rank-1 dataset, got rank 2"]}
boundary_table/r_units_mm.h5:
  {reader: boundary_table, error: IoError, at: "/grid/r", expect: ["attribute 'units' is \"mm\", expected \"m\""]}
boundary_table/s_not_increasing.h5:
  {reader: boundary_table, error: IoError, at: "/grid/s", expect: ["increasing"]}
boundary_table/truncated.h5:
  {reader: boundary_table, error: IoError, at: "", expect: ["not an HDF5 file"]}
boundary_table/unknown_path_kind.h5:
  {reader: boundary_table, error: IoError, at: "/path", expect: ["kind \"spiral\" unknown (expected fixed, line or arc)"]}
boundary_table/unknown_ramp_shape.h5:
  {reader: boundary_table, error: IoError, at: "/time", expect: ["ramp_shape \"cubic\" unknown"]}

# ---- gmsh .msh: fdem::read_msh (gmsh gives a line number only for syntax errors; for the
# "Error loading" cases gmsh 4.8 itself says no more)
mesh/empty_file.msh:
  {reader: mesh, error: IoError, at: "", expect: ["no 4-node tetrahedra (gmsh type 4) found"]}
mesh/triangles_only.msh:
  {reader: mesh, error: IoError, at: "", expect: ["no 4-node tetrahedra (gmsh type 4) found"]}
mesh/garbage.msh:
  reader: mesh
  error: IoError
  at: ""
  expect: ["gmsh cannot read it: ", "line 1: syntax error"]
mesh/missing_node.msh:
  reader: mesh
  error: IoError
  at: ""
  expect: ["gmsh cannot read it: ", "Wrong node index 99"]
mesh/unsupported_version.msh:
  reader: mesh
  error: IoError
  at: ""
  expect: ["gmsh cannot read it: ", "Unknown MSH file version 9.9"]
mesh/truncated_nodes.msh:
  reader: mesh
  error: IoError
  at: ""
  expect: ["gmsh cannot read it: ", "Error loading"]
mesh/truncated_elements.msh:
  reader: mesh
  error: IoError
  at: ""
  expect: ["gmsh cannot read it: ", "Error loading"]
mesh/non_numeric_coordinate.msh:
  reader: mesh
  error: IoError
  at: ""
  expect: ["gmsh cannot read it: ", "Error loading"]

# ---- found by fuzzing
boundary_table/corrupt_path_group.h5:
  # Found by boundary_table_fuzz (tests/fuzz/regressions/boundary_table_fuzz/): a corrupted
  # object header of /path.
  {reader: boundary_table, error: IoError, at: "/path", expect: ["cannot be opened"]}
boundary_table/grid_r_extent_overflow.h5:
  # Found by boundary_table_fuzz: the dataspace of /grid/r claims 7.9e18 elements.
  reader: boundary_table
  error: IoError
  at: "/grid/r"
  expect: ["dataset"]

# ---- fdem checkpoints: fdem::read_checkpoint into the 6-tet simulation of
# tests/reliability/tiny_simulation.hpp, identity "bad-inputs-case" (written by make_h5_bad_inputs)
checkpoint/truncated.h5:
  {reader: checkpoint, error: IoError, at: "", expect: ["cannot open as HDF5"]}
checkpoint/future_version.h5:
  {reader: checkpoint, error: IoError, at: "", expect: ["checkpoint schema version 99, this jetgroove reads versions 1 to 2"]}
checkpoint/another_case.h5:
  {reader: checkpoint, error: ConfigError, at: "", expect: ["checkpoint of another case: its fdem block hash another-case differs from this case's bad-inputs-case"]}
checkpoint/not_a_checkpoint.h5:
  {reader: checkpoint, error: IoError, at: "", expect: ["not a jetgroove fdem checkpoint (attribute schema)"]}
checkpoint/missing_positions.h5:
  {reader: checkpoint, error: IoError, at: "/simulation", expect: ['missing dataset "x"']}
checkpoint/another_model.h5:
  {reader: checkpoint, error: IoError, at: "/simulation/v", expect: ["expected 24 values, found 9 (checkpoint of another model?)"]}
