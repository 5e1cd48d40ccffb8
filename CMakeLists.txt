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
foreach(module common coupling/table coupling cfd fdem bench pipelines)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# Contract/kernel sub-libraries, unless their parent module already added them.
if(NOT TARGET pressure_profiles AND EXISTS ${PROJECT_SOURCE_DIR}/cfd/profiles/CMakeLists.txt)
  add_subdirectory(cfd/profiles)
endif()
if(NOT TARGET fdem_joints AND EXISTS ${PROJECT_SOURCE_DIR}/fdem/joints/CMakeLists.txt)
  add_subdirectory(fdem/joints)
endif()
if(NOT TARGET fdem_granite AND EXISTS ${PROJECT_SOURCE_DIR}/fdem/granite/CMakeLists.txt)
  add_subdirectory(fdem/granite)
endif()
add_subdirectory(tests)
if(JETGROOVE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
jetgroove_check_layering()
