# brazilian_macro.yaml at h 1 mm (contact 0.5 mm) and its half-rate rerun: the two coarse rows of
# docs/validation.md "Brazilian disc" (acceptance 4: the first break at the arc end, not the centre).
#   jetgroove fdem brazilian cases/materials/brazilian_macro_coarse.yaml   (~70 s CPU)
# Results in runs/brazilian/brazilian_macro_coarse/ (study.md, study.csv, curves.png).
brazilian:
  material_file: sidobre.yaml
  diameter: 10 mm
  thickness: 5 mm
  mesh_size: 1 mm
  contact_mesh_size: 0.5 mm   # within 2.6 mm of the loaded ends (scaled with mesh_size in the study)
  platen_speed: 1 m/s       # each platen; ~100 us to the peak, ~50 P-wave transits of the disc
  ramp_time: 10 us
  jaws: arc                 # curved jaws of the disc radius: near-uniform pressure over the arc (Hondros)
  contact_width: 2.6 mm     # jaw chord: 2 alpha = 2 asin(2.6 / 10) = 30.1 degrees
  joint_free_cap: 0 mm      # joints everywhere (continuum caps nucleate a crack at their edge)
  stop_fraction: 0.7
  study:
    mesh_sizes: [1 mm]
    rate_check: true
