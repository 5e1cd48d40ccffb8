# sidobre-jet-location: the benchmark with the jet axis on three microstructure locations
# (same grains, same flaws): how much the crater depends on what lies under the 1 mm jet.
sweep:
  name: sidobre-jet-location
  base: ../sidobre-benchmark
  parameters:
    - key: fdem.granite.jet_target.location
      values: [feldspar_center, quartz_center, biotite_quartz_boundary]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw]
