# Issue 11: which cracks carry the jet's water. fracture.aperture_threshold > 0 wets only broken
# joints opened wider than it (0, the default, wets every broken joint connected to the crater).
sweep:
  name: sidobre-wetting
  base: .
  parameters:
    - key: fdem.fracture.aperture_threshold
      values: [1e-9, 1e-6]
    - key: fdem.granite.defect_intensity
      values: [0.20, 0.30, 0.50]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
