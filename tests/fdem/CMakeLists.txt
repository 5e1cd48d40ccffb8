# fdem solver tests (label fdem): kernels, meshes, integrator, verification against analytic
# references. Each test states where its tolerance comes from.
foreach(name mesh tet_kernel simulation model_builder jet_block stage step_allocation crack_symmetry
             penalty_tradeoff)
  jetgroove_add_test(NAME fdem_${name}_test SOURCES ${name}_test.cpp LIBS fdem LABELS fdem)
endforeach()
# The fracture-to-crater chain in the solver (issue 6): labels fdem and fracture.
jetgroove_add_test(NAME fdem_crater_test SOURCES crater_test.cpp LIBS fdem LABELS fdem fracture)
# Issue 11: quasi-static equilibrium phase and the mobile removal policy.
jetgroove_add_test(NAME fdem_crater_mobility_test SOURCES crater_mobility_test.cpp LIBS fdem LABELS fdem fracture)
# Acceptance 6 (Macro block under the committed benchmark table): reads the golden table.
jetgroove_add_test(NAME fdem_crater_block_test SOURCES crater_block_test.cpp LIBS fdem LABELS fdem fracture)
target_compile_definitions(fdem_crater_block_test PRIVATE JETGROOVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Acceptance 7 (jet block symmetry) reads the same golden table.
target_compile_definitions(fdem_jet_block_test PRIVATE JETGROOVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
jetgroove_add_test(NAME fdem_contact_test SOURCES contact_test.cpp LIBS fdem LABELS fdem fracture)
jetgroove_add_test(NAME fdem_joint_output_test SOURCES joint_output_test.cpp LIBS fdem VTK::IOXML VTK::CommonDataModel VTK::CommonCore LABELS fdem)
# Joint-to-contact hand-over and the block on an incline (issue 6, acceptance 1).
jetgroove_add_test(NAME fdem_contact_handover_test SOURCES contact_handover_test.cpp LIBS fdem LABELS fdem fracture)
# Bound-based joint screen (issue 9 point 5): the bound, bitwise equality with the screen off.
jetgroove_add_test(NAME fdem_joint_screen_test SOURCES joint_screen_test.cpp LIBS fdem LABELS fdem)
# Joints inside the tet + node sweep (issue 9 point 1): bitwise the separate joint kernel.
jetgroove_add_test(NAME fdem_joint_sweep_test SOURCES joint_sweep_test.cpp LIBS fdem LABELS fdem)
# fdem.mesh.surround: jointed (issue 9 point 5): joint compliance only, surround joints never break.
jetgroove_add_test(NAME fdem_surround_test SOURCES surround_test.cpp LIBS fdem LABELS fdem)
# The surround's counts against hand counts, and in the fdem stage's manifest.
jetgroove_add_test(NAME fdem_surround_counts_test SOURCES surround_counts_test.cpp LIBS fdem LABELS fdem)
# Node kernels: the non-finite flag of the guard, the per-tet joint prefetch list (issue 9 point 1).
jetgroove_add_test(NAME fdem_node_kernel_test SOURCES node_kernel_test.cpp LIBS fdem LABELS fdem)
# fdem.contact.candidates is refused with contact off (a key that cannot act).
jetgroove_add_test(NAME fdem_contact_settings_test SOURCES contact_settings_test.cpp LIBS fdem LABELS fdem)
jetgroove_add_test(NAME fdem_absorbing_settings_test SOURCES absorbing_settings_test.cpp LIBS fdem LABELS fdem)
