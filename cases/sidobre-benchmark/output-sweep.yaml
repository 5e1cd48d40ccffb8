# Issue 9 point 5, output selection: the benchmark with every tet field and the joint series
# every 1 us ("write everything"), the case default (every field and the joint series every
# 10 us) and a minimal selection (displacement only, no joint series, one frame at the end).
# Output does not touch the physics: the crater must be bitwise the same in all three.
sweep:
  name: sidobre-benchmark-output
  base: .
  parameters:
    - key: fdem.output.vtu_interval
      values: [1 us, 10 us, 60 us]
      linked:
        - key: fdem.output.fields
          values: ["[]", "[]", "[displacement]"]
        - key: fdem.output.joints
          values: [true, true, false]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
