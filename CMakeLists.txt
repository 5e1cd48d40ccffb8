# jetgroove: one-way coupled CFD-to-FDEM pipeline for water-jet grooving of granite.
cmake_minimum_required(VERSION 3.25)
project(jetgroove VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JETGROOVE_WERROR "Treat warnings as errors (CI)" OFF)
option(JETGROOVE_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(JETGROOVE_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(JETGROOVE_NATIVE "Tune for the build machine (-march=native)" ON)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

include(JetgrooveDeps)      # find_package for every dependency, with Debian package names
include(JetgrooveWarnings)  # jetgroove_target_defaults()
include(JetgrooveLayering) # allowed edges of the target graph

enable_testing()
include(GoogleTest)

# Layering (STYLE.md): common <- coupling_table <- fdem ; common <- cfd ; common <- coupling;
# pipelines depends on all. tests/architecture checks these edges.
set(JETGROOVE_SKIP "" CACHE STRING "Module folders to leave out (development only)")
foreach(module common coupling/table coupling cfd fdem bench pipelines)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST JETGROOVE_SKIP)
    add_subdirectory(${module})
  endif()
endforeach()
# Contract/kernel sub-libraries (folder, target), unless their parent module already added them.
foreach(pair "cfd/profiles:pressure_profiles" "fdem/joints:fdem_joints" "fdem/fracture:fdem_fracture"
             "fdem/granite:fdem_granite")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 dir)
  list(GET pair 1 tgt)
  if(NOT TARGET ${tgt} AND EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST JETGROOVE_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(tests)
if(JETGROOVE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
jetgroove_check_layering()
