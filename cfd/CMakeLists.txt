# cfd: OpenFOAM submerged-jet cases -> pressure_profiles.h5. OpenFOAM runs as subprocesses;
# nothing here links it.
add_subdirectory(profiles)

add_library(cfd STATIC
  cfd_settings.cpp openfoam_case.cpp subprocess.cpp residual_log.cpp raw_surface.cpp
  extraction.cpp case_runner.cpp profile_import.cpp vtp_profile.cpp cfd_stage.cpp
  profile_metrics.cpp)
target_link_libraries(cfd PUBLIC common pressure_profiles PRIVATE Threads::Threads)
jetgroove_target_defaults(cfd)

# Validation driver for docs/validation.md (the standoff series, mesh levels, wall times).
add_executable(cfd_bench tools/cfd_bench.cpp)
target_link_libraries(cfd_bench PRIVATE cfd)
jetgroove_target_defaults(cfd_bench)
