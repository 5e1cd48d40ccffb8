# Issue 11 point 1: is it the cracks' own opening that stops the drilling rate falling with w0
# below ~0.75 um (docs/validation.md, "Where the onset splits, and the rate below 0.75 um")?
# Seed 1 (DI 0.3, feldspar centre, h 0.6 mm, fill_length hop) at w0 0.53 um drilled with K 3.92e-8
# m/(Pa s) (t0 1160 us) under fill_width `opening` (w = max(w0, opening)). Here fill_width `fixed`
# (w = w0). Written down before the run (session 13, 01:31 UTC): if the opening set that rate,
# K comes out near the law's 6.886e4 x w0^2 = 1.93e-8 m/(Pa s) (within the law's factor 1.39:
# 1.6e-8 to 2.7e-8), and the crater starts no earlier than with `opening` (t0 >= 1160 us);
# if K stays near 3.9e-8, the opening is not the cause.
# Result (02:19 UTC): K 1.782e-8 m/(Pa s), K / w0^2 6.34e4 (744 rows, 0.16 mm rms): inside the
# predicted range, so the opening was the cause; t0 (the fitted line's intercept) 920 us, not
# >= 1160 us as predicted, while the first removal was at 987 us under both rules.
# Added then (02:21 UTC), prediction first: seed 1 at w0 0.375 um (under `opening` K 5.05e-8,
# first removal 2496 us) gives K 6.886e4 x w0^2 = 9.68e-9 m/(Pa s) (8.3e-9 to 1.36e-8 within
# the law's factor 1.39) and a first removal near 2496 us again.
# Result (03:01 UTC, binary 7125369, two threads, 40 min): K 1.027e-8 m/(Pa s), K / w0^2 7.30e4
# (803 rows, 0.20 mm rms), inside the predicted range; first removal at 2441 us (2 % before
# 2496 us); 2.49 mm at 3297 us.
sweep:
  name: sidobre-fill-width
  base: .
  parameters:
    - key: fdem.fracture.fill_width
      values: [fixed]
    - key: fdem.fracture.fill_aperture
      values: [0.53e-6, 0.375e-6]
      linked:
        - key: fdem.time.end_time
          values: [2000e-6, 3300e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
