# pressure_profiles: the pressure_profiles.h5 contract (cfd writes it, coupling reads it).
add_library(pressure_profiles STATIC pressure_profiles.cpp)
target_link_libraries(pressure_profiles PUBLIC common hdf5::hdf5_cpp hdf5::hdf5)
jetgroove_target_defaults(pressure_profiles)
