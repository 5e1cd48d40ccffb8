# How far a run's drilling rate moves under a perturbation that changes nothing physical: seed 1
# at w0 0.375 um under fill_width fixed (fill-width-sweep.yaml's second run: K 1.027e-8 m/(Pa s),
# first removal 2441 us, 2.49 mm at 3297 us) with the time step 1 % shorter (safety factor 0.99),
# no fast forward. The sequence of breaks is sensitive to any change; this measures that noise,
# against which fast-forward-sweep.yaml's difference is judged (the fast forward at 0.375 um: K
# 1.403e-8, +37 %, first removal 1959 us, 2.91 mm at 3300 us; docs/validation.md "Fast forward").
# Written down before the run (session 14, 04:38 UTC): if the fast forward's +37 % is the
# model's own noise, this run's K differs from 1.027e-8 by a comparable amount (>= 15 %).
# Result (06:04 UTC, binary c099c77, 84 min at one thread beside other runs, 1 049 500 steps):
# the same 1.21 / 1.95 mm steps at 2496 / 2707 us, then 2.40 mm at 2734 us (reference 2923), 3.33
# mm at the end (reference 2.49): K 1.67e-8, +63 %, so the prediction held: the fast forward's
# +37 % is inside the model's own noise.
sweep:
  name: sidobre-fill-width-noise
  base: .
  parameters:
    - key: fdem.fracture.fill_width
      values: [fixed]
    - key: fdem.time.safety_factor
      values: [0.99]
    - key: fdem.fracture.fill_aperture
      values: [0.375e-6]
    - key: fdem.time.end_time
      values: [3300e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
