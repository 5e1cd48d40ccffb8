# Tests of fdem_fracture (contact, fragments, wetted surface, crater metrics), label fracture.
foreach(name contact_detector contact_potential contact_forces fragments wetted_surface crater_metrics
             fracture_settings contact_dynamics crater_report bonded_friction)
  jetgroove_add_test(NAME fracture_${name}_test SOURCES ${name}_test.cpp LIBS fdem_fracture
                     LABELS fracture)
endforeach()
# fdem.contact.candidates (issue 9 point 5): all vs free_faces through the solver (needs fdem).
jetgroove_add_test(NAME fracture_contact_candidates_test SOURCES contact_candidates_test.cpp LIBS fdem
                   LABELS fracture)
