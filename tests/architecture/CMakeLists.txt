add_test(NAME architecture_include_graph COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py)
add_test(NAME architecture_cmake_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_check_test.sh
         ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_include_graph architecture_cmake_check PROPERTIES LABELS architecture)
