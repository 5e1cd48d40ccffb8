# Issue 11: a blind test of the filling-limited drilling law below the apertures it was fitted on
# (docs/validation.md, "Filling-limited drilling law": seed 1, DI 0.3, feldspar centre, w0 4.24 /
# 3 / 2.12 um give K / w0^2 = 5.825e4 1/(Pa s m) (mean) and onsets t0 = 18.7 us + 1.51e-16 m^2 s
# / w0^2). Written down before these runs (session 12, 22:27 UTC), from that law: w0 1.06 um
# (rate / 4 of 2.12 um) starts at 153 us and is 2.10 / 3.53 / 4.22 mm deep at 300 / 400 / 450 us;
# w0 0.75 um (rate / 8) starts at 287 us and is 1.52 / 2.95 / 3.67 mm deep at 500 / 700 / 800 us.
# The 3 um run (150 us) repeats the law's middle point on the binary of these runs.
sweep:
  name: sidobre-filling-blind
  base: .
  parameters:
    - key: fdem.fracture.fill_aperture
      values: [0.75e-6, 1.06e-6, 3e-6]
      linked:
        - key: fdem.time.end_time
          values: [800e-6, 450e-6, 150e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
