# Issue 11 point 1: the four settings of targets-sweep.yaml that never start a crater at DI 0.3
# (seeds 4 and 6 on the quartz centre, seed 7 on the feldspar and quartz centres) at DI 0.35 and
# 0.40, finite crack filling w0 3 um, 100 us: does a somewhat larger DI start them?
sweep:
  name: sidobre-di-nocrater
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [4, 6, 7, 7]
      linked:
        - key: fdem.granite.jet_target.location
          values: [quartz_center, quartz_center, feldspar_center, quartz_center]
    - key: fdem.granite.defect_intensity
      values: [0.35, 0.4]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
