# Finds every third-party dependency; a missing one stops configure naming the Debian package.
macro(jetgroove_require name debian_pkg)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "jetgroove: ${name} not found. Install the Debian package: "
                        "apt-get install ${debian_pkg}  (./jetgroove does this for you)")
  endif()
endmacro()

jetgroove_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
jetgroove_require(yaml-cpp libyaml-cpp-dev 0.7)
jetgroove_require(HDF5 libhdf5-dev 1.10 COMPONENTS C CXX)
jetgroove_require(OpenMP "libgomp1 (part of gcc)")
jetgroove_require(GTest "libgtest-dev libgmock-dev" 1.12)
jetgroove_require(Gmsh libgmsh-dev 4.8)
jetgroove_require(VTK libvtk9-dev 9.1 COMPONENTS CommonCore CommonDataModel IOXML IOLegacy)
jetgroove_require(Threads "libc6-dev")
