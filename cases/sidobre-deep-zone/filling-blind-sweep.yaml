# Issue 11: a blind test of the filling-limited drilling law below the apertures it was fitted on
# (docs/validation.md, "Filling-limited drilling law": seed 1, DI 0.3, feldspar centre, w0 4.24 /
# 3 / 2.12 um give K / w0^2 = 5.825e4 1/(Pa s m) (mean) and onsets t0 = 18.7 us + 1.51e-16 m^2 s /
# w0^2). Written down before these runs (session 12, committed in 2471ba0 at 22:22 UTC), from that
# law: w0 1.06 um (rate / 4 of 2.12 um) starts at 153 us and is 2.10 / 3.53 / 4.22 mm deep at 300
# / 400 / 450 us; w0 0.75 um (rate / 8) starts at 287 us and is 1.52 / 2.95 / 3.67 mm deep at 500
# / 700 / 800 us. The 3 um run (150 us) repeats the law's middle point on the binary of these
# runs. At 22:29 (the 0.75 um run at 484 us with nothing removed, the 1.06 um run's first removal
# at 296 us: both onsets later than predicted) the 0.75 um run was stopped and its end moved from
# 800 to 1200 us (the same law: 4.91 / 5.84 mm at 1000 / 1200 us); the run is deterministic, so
# its first 800 us are those of the stopped run. The 3 um run gave K / w0^2 7.36e4, not 5.89e4 as
# on session 7's binary (session 9's wide-gap rule came between), so the law's other two
# apertures, 4.24 and 2.12 um, were added (22:35) to have the whole series on one binary.
sweep:
  name: sidobre-filling-blind
  base: .
  parameters:
    - key: fdem.fracture.fill_aperture
      values: [0.75e-6, 1.06e-6, 3e-6, 2.12e-6, 4.24e-6]
      linked:
        - key: fdem.time.end_time
          values: [1200e-6, 450e-6, 150e-6, 300e-6, 75e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
