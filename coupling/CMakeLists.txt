# coupling: profile fits, standoff decay, time/path, boundary-table building, pressure maps,
# the coupling stage entry point and the pressure-map regression (jetgroove regress).
add_library(coupling STATIC
  profile_shape.cpp standoff_decay.cpp jet_model.cpp coupling_settings.cpp pressure_map.cpp
  coupling_plots.cpp coupling_stage.cpp regression.cpp)
target_link_libraries(coupling PUBLIC common coupling_table pressure_profiles Eigen3::Eigen
                      PRIVATE ${VTK_LIBRARIES})
jetgroove_target_defaults(coupling)
