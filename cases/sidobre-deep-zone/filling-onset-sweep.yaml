# Issue 11: where the filling law's onset t0 = a + b / w0^2 splits (docs/validation.md, "The
# filling law below its apertures"). On one binary seed 1's five apertures 4.24-0.75 um fit
# a 7.5 us, b 2.985e-16 m^2 s (the four runs to 1.06 um) as well as a 21.4 us, b 2.41e-16 (all
# five), and the 0.2 s extrapolation moves by a factor ~2 between them. Written down before these
# runs (session 12, 23:05 UTC), with K / w0^2 6.886e4 1/(Pa s m) (the five runs' mean): seed 1 at
# w0 0.53 um starts at 1070 us and is 0.97 / 1.81 / 2.24 mm deep at 1300 / 1500 / 1600 us under the
# first split, at 879 us and 1.78 / 2.62 / 3.04 mm under the second. Seed 2 (feldspar centre) at
# 1.06 and 3 um: its own onset split on this binary, for the seeds-and-targets windows that use
# one 3 um run per setting. Result (23:41): 0.53 um started at 987 us, t0 1160 us (the first split
# was nearer), but its K / w0^2 came out 1.40e5, twice the five runs': K 3.92e-8 m/(Pa s), about
# 0.75 um's 3.55e-8. Added then (23:44), predictions first: seed 1 at 0.375 um starts at 2130 us
# (first split) and is 0.57 / 0.99 / 1.42 mm deep at 2400 / 2600 / 2800 us if K follows w0^2
# (6.886e4 w0^2), 2.31 / 4.01 / 5.35 mm if it stays at 0.53 um's K.
sweep:
  name: sidobre-filling-onset
  base: .
  parameters:
    - key: fdem.fracture.fill_aperture
      values: [0.53e-6, 1.06e-6, 3e-6, 0.375e-6]
      linked:
        - key: fdem.time.end_time
          values: [1600e-6, 450e-6, 100e-6, 2800e-6]
        - key: fdem.granite.seed
          values: [1, 2, 2, 1]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
