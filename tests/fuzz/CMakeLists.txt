# libFuzzer targets (configure with the `fuzz` preset: clang, JETGROOVE_FUZZ=ON). Run each with
#   build-fuzz/tests/fuzz/<target> -max_total_time=600 -jobs=1 tests/fuzz/corpus/<name>
# (docs/reliability.md has the exact commands and the measured figures).
function(jetgroove_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

# The readers live in the libraries, so the libraries need coverage instrumentation too
# (fuzzer-no-link) or libFuzzer would only see the few edges of the target file. This only
# affects the build-fuzz tree.
foreach(lib common pressure_profiles cfd coupling_table pipelines)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endif()
endforeach()

jetgroove_add_fuzzer(config_fuzz config_fuzz.cpp)
target_link_libraries(config_fuzz PRIVATE pipelines)
jetgroove_add_fuzzer(profile_fuzz profile_fuzz.cpp)
target_link_libraries(profile_fuzz PRIVATE cfd)
jetgroove_add_fuzzer(boundary_table_fuzz boundary_table_fuzz.cpp)
target_link_libraries(boundary_table_fuzz PRIVATE coupling_table)
