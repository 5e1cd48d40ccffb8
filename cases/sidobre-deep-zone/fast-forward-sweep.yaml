# fdem.time.fast_forward against the step-by-step runs it must reproduce (docs/fdem.md "Fast
# forward"): seed 1 (DI 0.3, feldspar centre, h 0.6 mm, fill_length hop, fill_width fixed) at
# w0 0.375 and 0.53 um, the two runs of fill-width-sweep.yaml (session 13, without the fast
# forward: K 1.027e-8 / 1.782e-8 m/(Pa s), first removal 2441 / 987 us, 2.49 mm at 3297 us /
# 3.95 mm at 1987 us, fdem wall 40 min at two threads / 43 min at one).
# Written down before the runs (session 14, 04:03 UTC): from those runs' crater.csv (a change in
# broken joints, removals or wetted faces every 1 us row at most), a 5 us window leaves ~1315 /
# ~1353 us of their 3297 / 2000 us to compute, so the steps (and the fdem wall on an equally
# loaded machine) should fall by ~2.5x / ~1.5x;
# the crater should be the step-by-step run's within its own noise: K within 10 % and the first
# removal within 5 % (the jump lands on the next wetting to a refresh interval, but the state
# the rock waits in is not damped further during a jump, so the sequence of breaks can differ).
# Result (05:26 UTC, binary c099c77, one thread beside two other runs, ~70 min): steps / 2.71
# (384 306 against 1 040 555) and / 1.64 (386 963 against 634 248), as predicted; the main descent
# starts at the same microsecond (1.21 mm at 2496 / 1258 us in both); K 1.403e-8 (+37 %, missed:
# one tet step to 2.91 mm came 265 us earlier) and 1.655e-8 (-7 %); first removal (a lone 3-tet
# fragment at 0.70 mm) 1959 and 1130 us (-20 % / +14 %, missed); docs/validation.md "The fast
# forward, and seed 1 jetted for the whole 0.2 s".
sweep:
  name: sidobre-fast-forward
  base: .
  parameters:
    - key: fdem.fracture.fill_width
      values: [fixed]
    - key: fdem.time.fast_forward.enabled
      values: [true]
    - key: fdem.fracture.fill_aperture
      values: [0.375e-6, 0.53e-6]
      linked:
        - key: fdem.time.end_time
          values: [3300e-6, 2000e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
