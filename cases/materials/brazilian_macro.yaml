# Brazilian-disc virtual test, homogeneous Macro Sidobre granite (issue 7, acceptance 4):
#   jetgroove fdem brazilian cases/materials/brazilian_macro.yaml
# Two mesh sizes and a half-rate rerun of the first; results in runs/brazilian/brazilian_macro/
# (study.md, study.csv, curves.png, one folder per run). docs/validation.md "Brazilian disc".
brazilian:
  material_file: sidobre.yaml
  diameter: 10 mm
  thickness: 5 mm
  mesh_size: 0.7 mm
  contact_mesh_size: 0.35 mm  # within 2.6 mm of the loaded ends (scaled with mesh_size in the study)
  platen_speed: 1 m/s       # each platen; ~100 us to the peak, ~50 P-wave transits of the disc
  ramp_time: 10 us
  jaws: arc                 # curved jaws of the disc radius: near-uniform pressure over the arc (Hondros)
  contact_width: 2.6 mm     # jaw chord: 2 alpha = 2 asin(2.6 / 10) = 30.1 degrees
  joint_free_cap: 0 mm      # joints everywhere (continuum caps nucleate a crack at their edge)
  stop_fraction: 0.7
  study:
    mesh_sizes: [0.7 mm, 0.6 mm]
    rate_check: true
