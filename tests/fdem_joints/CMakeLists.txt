# fdem joint-element tests: label `fdem`.
jetgroove_add_test(NAME fdem_joint_law_test SOURCES joint_law_test.cpp
                   LIBS fdem_joints LABELS fdem)
jetgroove_add_test(NAME fdem_joint_element_test SOURCES joint_element_test.cpp
                   LIBS fdem_joints LABELS fdem)
