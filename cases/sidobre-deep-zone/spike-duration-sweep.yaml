# The water-hammer spike's duration (spike-targets-sweep.yaml uses 1 us): the four settings that
# never crater without a spike (seeds 4 and 6 on the quartz centre, seed 7 on both centres) with
# the same 1 GPa peak over 0.33 us, the time a release wave takes from the edge of a 1 mm jet to
# its axis (0.5 mm / ~1500 m/s). DI 0.3, w0 3 um, 100 us as in spike-targets-sweep.yaml.
sweep:
  name: sidobre-spike-duration
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [4, 6, 7, 7]
      linked:
        - key: fdem.granite.jet_target.location
          values: [quartz_center, quartz_center, feldspar_center, quartz_center]
    - key: coupling.time.spike_peak
      values: [1 GPa]
    - key: coupling.time.spike_duration
      values: [0.33 us]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
