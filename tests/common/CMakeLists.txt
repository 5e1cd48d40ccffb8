jetgroove_add_test(NAME common_config_test SOURCES config_test.cpp LIBS common LABELS "common;config")
jetgroove_add_test(NAME common_files_test SOURCES files_test.cpp LIBS common LABELS common)
