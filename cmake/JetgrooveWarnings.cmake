# Common compile settings for every jetgroove target.
function(jetgroove_target_defaults tgt)
  target_compile_options(${tgt} PRIVATE -Wall -Wextra -Wpedantic)
  if(JETGROOVE_WERROR)
    target_compile_options(${tgt} PRIVATE -Werror)
  endif()
  if(JETGROOVE_NATIVE)
    target_compile_options(${tgt} PRIVATE -march=native)
  endif()
  if(JETGROOVE_SANITIZE)
    target_compile_options(${tgt} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${tgt} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# jetgroove_add_test(NAME name SOURCES ... LIBS ... LABELS ...)
function(jetgroove_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  jetgroove_target_defaults(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  # gtest_discover_tests splits list-valued PROPERTIES, so labels are set by a script that runs
  # after the discovered tests are included (it sees their names in ${T_NAME}_TESTS).
  set(labels_file "${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}_labels.cmake")
  file(WRITE "${labels_file}"
       "if(${T_NAME}_TESTS)\n  set_tests_properties(\${${T_NAME}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_file}")
endfunction()
