# Issue 11 point 1 by simulation: seed 1 (DI 0.3, feldspar centre, h 0.6 mm, fill_length hop,
# fill_width fixed) jetted for the experiments' 0.2 s, with fdem.time.fast_forward (docs/fdem.md
# "Fast forward") skipping the quiet waits for the water.
# Written down before the run (session 14, 04:03 UTC), from the two fixed-width runs at 0.53 and
# 0.375 um (session 13; `docs/analysis/filling_rate_law.py runs/sidobre-fill-width/*/ --w0
# 0.052e-6`: K / w0^2 6.34e4 / 7.30e4, onset t0 = -174 us + 3.072e-16 m^2 s / w0^2): at w0
# 0.052 um the crater starts at t0 ~ 0.114 s (first removal, scaled as 1 / w0^2 from 987 / 2441
# us: 0.103 / 0.127 s) and is 3.24 / 3.73 mm deep at 0.2 s (each run's own law; the law's K
# scatter over seed 1's seven apertures, a factor 1.39, widens that to ~2.5-4.5 mm).
# Result (05:40 UTC, binary c099c77, 88 min at one thread beside two other runs, 828 126 steps, 253
# jumps skipping 0.197 s): first removal 0.1029 s (inside the prediction), 4.51 mm deep at 0.2 s
# (above the two runs' 3.24 / 3.73 mm, at the top of the ~2.5-4.5 mm band), K / w0^2 8.33e4,
# 8.55 mm3 and 125 fragments removed.
sweep:
  name: sidobre-direct-0.2s
  base: .
  parameters:
    - key: fdem.fracture.fill_width
      values: [fixed]
    - key: fdem.time.fast_forward.enabled
      values: [true]
    - key: fdem.fracture.fill_aperture
      values: [0.052e-6]
    - key: fdem.time.end_time
      values: [0.2]
    - key: fdem.output.vtu_interval
      values: [200e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
