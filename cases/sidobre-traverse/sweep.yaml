# sidobre-traverse: the traversing jet (157 mm/s, 20 RPM at 75 mm radius) over 5 mm of
# Sidobre granite, started on a feldspar centre and on a biotite-quartz boundary.
sweep:
  name: sidobre-traverse
  base: case.yaml
  parameters:
    - key: fdem.granite.jet_target.location
      values: [feldspar_center, biotite_quartz_boundary]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints]
