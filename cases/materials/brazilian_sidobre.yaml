# Brazilian-disc virtual test, Sidobre microstructure (issue 7, acceptance 5): DI 0 and 0.3,
# 5 seeds each (flaws drawn with the microstructure seed):
#   jetgroove fdem brazilian cases/materials/brazilian_sidobre.yaml
# Results in runs/brazilian/brazilian_sidobre/ (study.md: strengths, mean and scatter per DI).
brazilian:
  material_file: sidobre.yaml
  diameter: 10 mm
  thickness: 5 mm
  mesh_size: 1 mm           # coarse: 1.5-5 mm grains are 1.5-5 tets across (CPU budget here)
  platen_speed: 1 m/s
  ramp_time: 10 us
  contact_width: 2 mm
  joint_free_cap: 1 mm
  stop_fraction: 0.7
  microstructure:
    seed: 1
    defect_intensity: 0
  study:
    seeds: [1, 2, 3, 4, 5]
    defect_intensities: [0, 0.3]
