# The session-2 loading (flat platens, 2 mm contact, 1 mm continuum caps, h 1 mm) on the
# homogeneous Macro granite: the check in docs/validation.md "Brazilian disc" (acceptance 5) that
# brazilian_sidobre.yaml's loading still gives session 2's peak (582.977 N in 25 140 steps).
#   jetgroove fdem brazilian cases/materials/brazilian_macro_flat.yaml   (~4 s CPU)
brazilian:
  material_file: sidobre.yaml
  diameter: 10 mm
  thickness: 5 mm
  mesh_size: 1 mm
  platen_speed: 1 m/s
  ramp_time: 10 us
  contact_width: 2 mm
  joint_free_cap: 1 mm
  stop_fraction: 0.7
