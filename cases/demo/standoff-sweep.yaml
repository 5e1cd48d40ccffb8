# The demo at the two standoffs its CFD computes (3 and 6 mm): one OpenFOAM series, two
# boundary tables and craters.
sweep:
  name: demo-standoff
  base: case.yaml
  parameters:
    - key: coupling.standoff
      values: [3 mm, 6 mm]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints]
