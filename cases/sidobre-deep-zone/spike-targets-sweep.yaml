# Issue 11 point 1 with the water-hammer transient at first impact (PHYSICS.md section 2:
# rho c v ~ 1 GPa lasting microseconds): targets-sweep.yaml's fifteen settings (five seeds x
# three jet targets, DI 0.3, finite crack filling w0 3 um, 100 us) with a spike of 1 GPa above Pb
# at the jet axis (the boundary table's radial shape, so ~0 at the loaded radius) falling
# linearly to zero over 1 us, then the 20 us ramp as before. Without the spike four of the
# fifteen never start a crater (docs/validation.md, "Five seeds x three jet targets").
sweep:
  name: sidobre-spike-targets
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [4, 6, 7, 7, 3, 3, 4, 6, 6, 7, 2, 2, 2, 3, 4]
      linked:
        - key: fdem.granite.jet_target.location
          values: [quartz_center, quartz_center, feldspar_center, quartz_center,
                   quartz_center, biotite_quartz_boundary, biotite_quartz_boundary,
                   feldspar_center, biotite_quartz_boundary, biotite_quartz_boundary,
                   feldspar_center, quartz_center, biotite_quartz_boundary,
                   feldspar_center, feldspar_center]
    - key: coupling.time.spike_peak
      values: [1 GPa]
    - key: coupling.time.spike_duration
      values: [1 us]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
