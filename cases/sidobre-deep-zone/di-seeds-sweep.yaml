# Issue 11 point 1, second part: DI 0.20 and 0.25 against 0.30 on the five seeds of
# targets-sweep.yaml (feldspar centre, finite crack filling w0 3 um, 100 us). Session 9;
# docs/validation.md, "Five seeds x three jet targets".
sweep:
  name: sidobre-di-seeds
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [2, 3, 4, 6, 7]
    - key: fdem.granite.defect_intensity
      values: [0.2, 0.25]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
