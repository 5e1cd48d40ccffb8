# Issue 11 point 2 / issue 9 point 4(c): with fill_length `distance` the w0 3 um crater of
# fill-length-resolution-sweep.yaml reaches the zone floor (~9.4 mm) by ~55 us, so its drilling
# rate rests on ~20 rows. Here w0 1.5 um (rate ~ w0^2: a quarter) keeps it inside the zone for
# longer, at four element sizes of the fracturable zone (DI 0.3, seed 1, feldspar centre).
sweep:
  name: sidobre-fill-distance-resolution
  base: .
  parameters:
    - key: fdem.mesh.h_fine
      values: [0.7 mm, 0.6 mm, 0.5 mm, 0.4 mm]
    - key: fdem.fracture.fill_length
      values: [distance]
    - key: fdem.fracture.fill_aperture
      values: [1.5e-6]
    - key: fdem.time.end_time
      values: [120e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
