# common: config layer, errors, logging, progress, files/hashes, manifests, HDF5 helpers.
# Depends on nothing of jetgroove.
add_library(common STATIC
  config.cpp units.cpp log.cpp progress.cpp files.cpp manifest.cpp h5.cpp nozzle.cpp plot.cpp
  interrupt.cpp)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(common PUBLIC yaml-cpp hdf5::hdf5_cpp hdf5::hdf5 PRIVATE Threads::Threads)
target_compile_definitions(common PUBLIC JETGROOVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           JETGROOVE_VERSION="${PROJECT_VERSION}")
jetgroove_target_defaults(common)
