# Unit, physics and regression tests, one folder per stage (CTest labels per stage).
foreach(dir common architecture analysis coupling regression cfd fdem fdem_joints fracture granite pipelines reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST JETGROOVE_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
