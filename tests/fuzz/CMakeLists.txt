# libFuzzer targets (configure with the `fuzz` preset: clang, JETGROOVE_FUZZ=ON). Run each with
#   build-fuzz/tests/fuzz/<target> -max_total_time=600 tests/fuzz/corpus/<name>
function(jetgroove_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()
jetgroove_add_fuzzer(config_fuzz config_fuzz.cpp)
target_link_libraries(config_fuzz PRIVATE pipelines)
