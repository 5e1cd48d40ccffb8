# Issue 11 point 2: the DI study on the deep-zone benchmark, 7 defect intensities x 2 seeds
# (docs/validation.md "DI study"). ~2 h of one core in all; `--jobs 2` with OMP_NUM_THREADS=1.
sweep:
  name: sidobre-di-study
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [1, 2]
    - key: fdem.granite.defect_intensity
      values: [0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.50]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, removed_tets, broken_joints, broken_flaw, end_time_s, early_stopped, fdem_wall_s, fdem_steps]
