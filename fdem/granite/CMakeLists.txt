# fdem_granite: granite microstructure (material library, power-diagram grains, joint roles,
# defects, jet targeting, cross-section images, Brazilian-disc setup). Links common + fdem_joints.
add_library(fdem_granite STATIC
  material_library.cpp power_diagram.cpp microstructure.cpp joint_roles.cpp jet_target.cpp
  granite_settings.cpp section_image.cpp brazilian_setup.cpp granite_model.cpp)
target_include_directories(fdem_granite PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem_granite PUBLIC common fdem_joints)
jetgroove_target_defaults(fdem_granite)

# Validation command (docs/validation.md "Granite"), not part of the library.
add_executable(granite_report granite_report_main.cpp)
target_link_libraries(granite_report PRIVATE fdem_granite)
jetgroove_target_defaults(granite_report)
