# Issue 11 point 1, second part, with the water-hammer spike of spike-targets-sweep.yaml (1 GPa
# above Pb at the axis, falling to zero over 1 us): DI 0.20 and 0.25 on three of its seeds
# (feldspar centre, finite crack filling w0 3 um, 100 us), against the same seeds at DI 0.30 in
# spike-targets-sweep.yaml. Without the spike: di-seeds-sweep.yaml.
sweep:
  name: sidobre-spike-di-seeds
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [2, 3, 4]
    - key: fdem.granite.defect_intensity
      values: [0.2, 0.25]
    - key: coupling.time.spike_peak
      values: [1 GPa]
    - key: coupling.time.spike_duration
      values: [1 us]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
