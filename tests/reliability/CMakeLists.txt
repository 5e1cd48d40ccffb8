# Reliability tests (issue 10): the bad-input catalogue. Label `reliability`.
jetgroove_add_test(NAME bad_inputs_test SOURCES bad_inputs_test.cpp LIBS pipelines fdem fdem_granite
                   LABELS "reliability")
target_compile_definitions(bad_inputs_test PRIVATE JETGROOVE_BINARY="$<TARGET_FILE:jetgroove>")
add_dependencies(bad_inputs_test jetgroove)

# Writes the HDF5 bad inputs and the boundary-table fuzz seed (not a test; see its header).
add_executable(make_h5_bad_inputs make_h5_bad_inputs.cpp)
jetgroove_target_defaults(make_h5_bad_inputs)
target_link_libraries(make_h5_bad_inputs PRIVATE pressure_profiles coupling_table)
