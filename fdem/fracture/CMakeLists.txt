# fdem_fracture: solver-independent kernels of the fracture-to-crater chain (contact detection
# and interaction, fragments, wetted surface, crater metrics). Depends only on common; the
# fdem solver calls it through plain arrays.
add_library(fdem_fracture STATIC
  bonded_friction.cpp contact_detector.cpp contact_potential.cpp contact_forces.cpp fragments.cpp
  removal_policy.cpp wetted_surface.cpp
  crater_metrics.cpp crater_report.cpp detection_benchmark.cpp fracture_settings.cpp)
target_include_directories(fdem_fracture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_fracture PUBLIC common OpenMP::OpenMP_CXX)
jetgroove_target_defaults(fdem_fracture)

# Benchmark command (not a test): detection cost exponent over 1e4..1e6 tets.
add_executable(fdem_fracture_bench detection_benchmark_main.cpp)
target_link_libraries(fdem_fracture_bench PRIVATE fdem_fracture)
jetgroove_target_defaults(fdem_fracture_bench)
