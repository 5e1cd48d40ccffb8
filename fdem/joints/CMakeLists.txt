# fdem_joints: the 6-node joint element (cohesive law + kernel) of the FDEM solver.
# Depends only on common; the fdem target links it.
add_library(fdem_joints STATIC joint_element.cpp)
target_include_directories(fdem_joints PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_joints PUBLIC common)
jetgroove_target_defaults(fdem_joints)
