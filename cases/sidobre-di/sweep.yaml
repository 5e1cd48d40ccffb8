# sidobre-di: the benchmark at defect intensities 0.20, 0.25 and 0.30 (the calibration knob;
# PHYSICS.md section 4: fragments were freed only at 0.30 in the published model).
sweep:
  name: sidobre-di
  base: ../sidobre-benchmark
  parameters:
    - key: fdem.granite.defect_intensity
      values: [0.20, 0.25, 0.30]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw]
