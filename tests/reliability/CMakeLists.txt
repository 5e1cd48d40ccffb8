# Reliability tests (issue 10): the bad-input catalogue, checkpoint/restart, the non-finite
# guard, stability stress tests, external tool failures. Label `reliability`.
jetgroove_add_test(NAME bad_inputs_test SOURCES bad_inputs_test.cpp LIBS pipelines fdem fdem_granite
                   LABELS "reliability")
target_compile_definitions(bad_inputs_test PRIVATE JETGROOVE_BINARY="$<TARGET_FILE:jetgroove>")
add_dependencies(bad_inputs_test jetgroove)

# Writes the HDF5 bad inputs and the boundary-table fuzz seed (not a test; see its header).
add_executable(make_h5_bad_inputs make_h5_bad_inputs.cpp)
jetgroove_target_defaults(make_h5_bad_inputs)
target_link_libraries(make_h5_bad_inputs PRIVATE pressure_profiles coupling_table fdem)

# Checkpoint/restart (kill and resume, bitwise) and the non-finite guard.
jetgroove_add_test(NAME checkpoint_test SOURCES checkpoint_test.cpp LIBS fdem LABELS "reliability;fdem")

# Stability stress tests: safety-factor sweep, extreme conditions, long elastic run.
jetgroove_add_test(NAME stability_test SOURCES stability_test.cpp LIBS fdem LABELS "reliability;fdem")

# The fdem stage resumes an interrupted run from its checkpoint.
jetgroove_add_test(NAME stage_resume_test SOURCES stage_resume_test.cpp LIBS fdem LABELS "reliability;fdem")

# External tool and disk failures through `jetgroove run` (stand-in OpenFOAM, full disk,
# read-only run directory).
jetgroove_add_test(NAME external_tools_test SOURCES external_tools_test.cpp LIBS common LABELS "reliability;pipeline")
target_compile_definitions(external_tools_test PRIVATE JETGROOVE_BINARY="$<TARGET_FILE:jetgroove>")
add_dependencies(external_tools_test jetgroove)
