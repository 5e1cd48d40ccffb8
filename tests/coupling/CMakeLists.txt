# Tests of the coupling stage and of the boundary-table contract (CTest label: coupling).
jetgroove_add_test(NAME coupling_jet_load_test SOURCES jet_load_test.cpp
                   LIBS coupling_table LABELS coupling)
jetgroove_add_test(NAME coupling_boundary_table_test SOURCES boundary_table_test.cpp
                   LIBS coupling_table LABELS coupling)
jetgroove_add_test(NAME coupling_profile_shape_test SOURCES profile_shape_test.cpp
                   LIBS coupling LABELS coupling)
jetgroove_add_test(NAME coupling_standoff_decay_test SOURCES standoff_decay_test.cpp
                   LIBS coupling LABELS coupling)
jetgroove_add_test(NAME coupling_settings_test SOURCES coupling_settings_test.cpp
                   LIBS coupling LABELS coupling)

# Synthetic benchmark profiles + stage runner shared by the stage tests and the golden tool.
add_library(coupling_fixture STATIC coupling_fixture.cpp)
target_link_libraries(coupling_fixture PUBLIC coupling)
jetgroove_target_defaults(coupling_fixture)
add_executable(coupling_golden_tool coupling_golden_tool.cpp)
target_link_libraries(coupling_golden_tool PRIVATE coupling_fixture)
jetgroove_target_defaults(coupling_golden_tool)

jetgroove_add_test(NAME coupling_stage_test SOURCES coupling_stage_test.cpp
                   LIBS coupling_fixture LABELS coupling)
jetgroove_add_test(NAME coupling_regression_test SOURCES regression_test.cpp
                   LIBS coupling_fixture LABELS coupling)
jetgroove_add_test(NAME coupling_pressure_map_test SOURCES pressure_map_test.cpp
                   LIBS coupling LABELS coupling)
