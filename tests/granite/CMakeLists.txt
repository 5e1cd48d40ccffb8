# Granite microstructure tests (material library, grains, joint roles, defects, jet targeting,
# case block, cross-section image, Brazilian setup): label `granite`.
foreach(t material_library microstructure joint_roles defects jet_target granite_settings
          section_image brazilian_setup granite_model)
  jetgroove_add_test(NAME granite_${t}_test SOURCES ${t}_test.cpp LIBS fdem_granite LABELS granite)
endforeach()
# Through the solver (fdem): the case block in the model builder, and the Brazilian disc.
foreach(t model_builder brazilian)
  jetgroove_add_test(NAME granite_${t}_test SOURCES ${t}_test.cpp LIBS fdem LABELS granite)
endforeach()
