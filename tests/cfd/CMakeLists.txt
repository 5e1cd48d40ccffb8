# cfd tests: label `cfd`; those that run OpenFOAM also carry `openfoam`.
jetgroove_add_test(NAME cfd_pressure_profiles_test SOURCES pressure_profiles_test.cpp
                   LIBS pressure_profiles LABELS cfd)
jetgroove_add_test(NAME cfd_profile_import_test SOURCES profile_import_test.cpp LIBS cfd LABELS cfd)
jetgroove_add_test(NAME cfd_openfoam_case_test SOURCES openfoam_case_test.cpp LIBS cfd LABELS cfd)
jetgroove_add_test(NAME cfd_case_runner_test SOURCES case_runner_test.cpp LIBS cfd LABELS cfd)
# Runs OpenFOAM (Debian openfoam package) on a tiny mesh: a few seconds.
jetgroove_add_test(NAME cfd_openfoam_run_test SOURCES openfoam_run_test.cpp LIBS cfd LABELS "cfd;openfoam")
jetgroove_add_test(NAME cfd_stage_test SOURCES cfd_stage_test.cpp LIBS cfd LABELS cfd)
jetgroove_add_test(NAME cfd_extraction_test SOURCES extraction_test.cpp LIBS cfd LABELS cfd)
jetgroove_add_test(NAME cfd_benchmark_profiles_test SOURCES benchmark_profiles_test.cpp LIBS cfd LABELS cfd)
jetgroove_add_test(NAME cfd_subprocess_test SOURCES subprocess_test.cpp LIBS cfd LABELS "cfd;reliability")
