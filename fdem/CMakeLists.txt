# fdem: the combined finite-discrete element solver (tets, joints, explicit integration,
# loads, energy audit, output, the fdem stage, the crater chain). Depends on common,
# coupling_table, fdem_joints, fdem_fracture.
if(NOT TARGET fdem_joints AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/joints/CMakeLists.txt)
  add_subdirectory(joints)
endif()
add_library(fdem STATIC
  mesh.cpp topology.cpp tet_kernel.cpp joint_kernel.cpp loads.cpp node_kernel.cpp model.cpp
  time_step.cpp simulation.cpp output.cpp settings.cpp model_builder.cpp run_model.cpp stage.cpp crater.cpp
  brazilian.cpp brazilian_study.cpp
  crack_symmetry.cpp checkpoint.cpp crater_state.cpp)
target_include_directories(fdem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fdem PUBLIC common coupling_table fdem_joints fdem_fracture fdem_granite Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE Gmsh::Gmsh VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
jetgroove_target_defaults(fdem)
# The joint kernel's lane sqrt as one vector instruction: without errno semantics std::sqrt
# needs no branch to the library (correctly rounded either way, so bitwise the same).
set_source_files_properties(joint_kernel.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
