# Issue 9 table (e): the benchmark's crater vs the mass scaling factor (fdem.time.mass_scaling;
# the stable step grows with its square root), with the fdem stage's cost. 1 = the default.
sweep:
  name: sidobre-benchmark-mass-scaling
  base: .
  parameters:
    - key: fdem.time.mass_scaling
      values: [1, 4, 16]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
