# Issue 9 table (c) / issue 11 point 2 over seeds: the benchmark's crater vs the element size of
# the fracturable zone on four microstructure seeds (instant wetting ignites all or nothing, and
# the mesh moves that decision as a seed does, so one seed per level cannot rank the levels).
# The first axis varies fastest: one seed at the four levels, then the next seed, so a campaign
# cut short leaves whole seeds.
sweep:
  name: sidobre-benchmark-resolution-seeds
  base: .
  parameters:
    - key: fdem.mesh.h_fine
      values: [0.28 mm, 0.33 mm, 0.4 mm, 0.5 mm]
    - key: fdem.granite.seed
      values: [1, 2, 3, 4]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
