# Tests of the analysis scripts under docs/analysis (Debian's python3 carries numpy; a python3
# earlier on PATH, e.g. pyenv, may not).
if(EXISTS /usr/bin/python3)
  set(analysis_python /usr/bin/python3)
else()
  set(analysis_python python3)
endif()
add_test(NAME analysis_filling_rate_law COMMAND ${analysis_python} ${CMAKE_CURRENT_SOURCE_DIR}/filling_rate_law_test.py)
set_tests_properties(analysis_filling_rate_law PROPERTIES LABELS analysis)
add_test(NAME analysis_resolution_table COMMAND ${analysis_python} ${CMAKE_CURRENT_SOURCE_DIR}/resolution_table_test.py)
set_tests_properties(analysis_resolution_table PROPERTIES LABELS analysis)
add_test(NAME analysis_direct_runs COMMAND ${analysis_python} ${CMAKE_CURRENT_SOURCE_DIR}/direct_runs_test.py)
set_tests_properties(analysis_direct_runs PROPERTIES LABELS analysis)
