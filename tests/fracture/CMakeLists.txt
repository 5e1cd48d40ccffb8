# Tests of fdem_fracture (contact, fragments, wetted surface, crater metrics), label fracture.
foreach(name contact_detector contact_potential contact_forces fragments wetted_surface crater_metrics
             fracture_settings contact_dynamics crater_report bonded_friction)
  jetgroove_add_test(NAME fracture_${name}_test SOURCES ${name}_test.cpp LIBS fdem_fracture
                     LABELS fracture)
endforeach()
