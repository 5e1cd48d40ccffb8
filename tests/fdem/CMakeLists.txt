# fdem solver tests (label fdem): kernels, meshes, integrator, verification against analytic
# references. Each test states where its tolerance comes from.
foreach(name mesh tet_kernel simulation model_builder jet_block)
  jetgroove_add_test(NAME fdem_${name}_test SOURCES ${name}_test.cpp LIBS fdem LABELS fdem)
endforeach()
