# Brazilian-disc virtual test, homogeneous Macro Sidobre granite (issue 7, acceptance 4):
#   jetgroove fdem brazilian cases/materials/brazilian_macro.yaml
# Two mesh sizes and a half-rate rerun of the first; results in runs/brazilian/brazilian_macro/
# (study.md, study.csv, curves.png, one folder per run). docs/validation.md "Granite".
brazilian:
  material_file: sidobre.yaml
  diameter: 10 mm
  thickness: 5 mm
  mesh_size: 1 mm
  platen_speed: 1 m/s       # each platen; ~100 us to the peak, ~50 P-wave transits of the disc
  ramp_time: 10 us
  contact_width: 2 mm       # cushioned platens: 2 alpha ~ 23 degrees at P = pi D t T / 2
  joint_free_cap: 1 mm      # continuum caps under the platens: no contact crushing
  stop_fraction: 0.7
  study:
    mesh_sizes: [1 mm, 0.7 mm]
    rate_check: true
