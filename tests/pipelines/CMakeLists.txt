jetgroove_add_test(NAME pipelines_check_test SOURCES check_test.cpp LIBS pipelines LABELS "pipelines;config")
target_compile_definitions(pipelines_check_test PRIVATE JETGROOVE_BINARY="$<TARGET_FILE:jetgroove>")
add_dependencies(pipelines_check_test jetgroove)
