# coupling_table: the boundary_table.h5 contract and the JetLoad evaluator (linked by fdem).
# Depends only on common and HDF5.
add_library(coupling_table STATIC boundary_table.cpp boundary_table_reader.cpp jet_load.cpp)
target_link_libraries(coupling_table PUBLIC common hdf5::hdf5_cpp hdf5::hdf5)
jetgroove_target_defaults(coupling_table)
