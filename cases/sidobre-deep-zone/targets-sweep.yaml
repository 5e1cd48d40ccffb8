# Issue 11 point 1: the three jet targets on five microstructure seeds, DI 0.3, finite crack
# filling w0 3 um, 100 us (the filling-limited drilling law, docs/validation.md, is fitted to
# each run and extrapolated to the experiments' 0.2 s). Seeds 1 and 5 have no biotite-quartz
# boundary on their top surface (refused with that message), so the five seeds with all three
# targets are 2, 3, 4, 6 and 7. Seeds 2, 3, 4 on the feldspar centre and seed 2 on the quartz
# centre and on the boundary repeat runs of filling-sweep.yaml (the same settings). Session 9:
# eleven drill, four never start a crater (seeds 4 and 6 on the quartz centre, seed 7 on both
# centres); docs/validation.md, "Five seeds x three jet targets".
sweep:
  name: sidobre-targets
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [3, 3, 4, 4, 6, 6, 6, 7, 7, 7, 2, 2, 2, 3, 4]
      linked:
        - key: fdem.granite.jet_target.location
          values: [quartz_center, biotite_quartz_boundary, quartz_center, biotite_quartz_boundary,
                   feldspar_center, quartz_center, biotite_quartz_boundary,
                   feldspar_center, quartz_center, biotite_quartz_boundary,
                   feldspar_center, quartz_center, biotite_quartz_boundary,
                   feldspar_center, feldspar_center]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
