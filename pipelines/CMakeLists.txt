# pipelines: the command-line front end and the stage runner. Depends on every stage; no physics.
add_library(pipelines STATIC args.cpp case_file.cpp cli.cpp runner.cpp stages.cpp sweep.cpp calibrate.cpp report_document.cpp report_stage.cpp
            crater_section.cpp pressure_map_plot.cpp)
target_link_libraries(pipelines PUBLIC common bench cfd coupling fdem)
target_link_libraries(pipelines PRIVATE VTK::IOXML VTK::CommonDataModel VTK::CommonCore)  # crater_section
jetgroove_target_defaults(pipelines)

add_executable(jetgroove main.cpp)
target_link_libraries(jetgroove PRIVATE pipelines)
jetgroove_target_defaults(jetgroove)

# `ninja bench_run` runs the benchmarks (never part of ctest).
add_custom_target(bench_run COMMAND jetgroove bench WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL)
