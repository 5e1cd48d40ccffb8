# pipelines: the command-line front end and the stage runner. Depends on every stage; no physics.
add_library(pipelines STATIC args.cpp case_file.cpp cli.cpp runner.cpp stages.cpp sweep.cpp calibrate.cpp report_document.cpp report_stage.cpp
            crater_section.cpp pressure_map_plot.cpp threshold_model.cpp)
target_link_libraries(pipelines PUBLIC common bench cfd coupling fdem)
target_link_libraries(pipelines PRIVATE VTK::IOXML VTK::CommonDataModel VTK::CommonCore)  # crater_section
jetgroove_target_defaults(pipelines)

# Build-time provenance (git revision, module fingerprints), regenerated on every build and
# rewritten only when it changes, compiled into the executable alone so that a source change
# relinks nothing else.
set(JETGROOVE_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/jetgroove/build_info.hpp)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
add_custom_target(build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${JETGROOVE_BUILD_INFO}
          "-DBUILD=${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${JETGROOVE_BUILD_INFO}
  COMMENT "jetgroove build info (revision, module fingerprints)")
add_executable(jetgroove main.cpp build_info.cpp ${JETGROOVE_BUILD_INFO})
target_include_directories(jetgroove PRIVATE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(jetgroove build_info)
target_link_libraries(jetgroove PRIVATE pipelines)
jetgroove_target_defaults(jetgroove)
# jetgroove-bench (bench/) records the same build-time revision in its results.
if(TARGET jetgroove-bench)
  target_sources(jetgroove-bench PRIVATE build_info.cpp ${JETGROOVE_BUILD_INFO})
  target_include_directories(jetgroove-bench PRIVATE ${PROJECT_BINARY_DIR}/generated)
  add_dependencies(jetgroove-bench build_info)
endif()

# `ninja bench_run` runs the benchmarks (never part of ctest).
add_custom_target(bench_run COMMAND jetgroove bench WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL)
