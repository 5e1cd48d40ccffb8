# Issue 11: the share of the jet's increment above Pb reaching wetted crack faces
# (fdem.fracture.crack_pressure_factor; 1, the default, is the full jet pressure).
sweep:
  name: sidobre-crack-factor
  base: .
  parameters:
    - key: fdem.fracture.crack_pressure_factor
      values: [0.5, 0.2]
    - key: fdem.granite.defect_intensity
      values: [0.30]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
