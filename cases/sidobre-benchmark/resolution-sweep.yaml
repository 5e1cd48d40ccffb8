# Issue 9 table (c) / issue 11 point 2: the benchmark's crater vs the element size of the
# fracturable zone (three levels; 0.4 mm is the case default), with the fdem stage's cost.
sweep:
  name: sidobre-benchmark-resolution
  base: .
  parameters:
    - key: fdem.mesh.h_fine
      values: [0.5 mm, 0.4 mm, 0.33 mm]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
