# What the fast forward's quiet window costs and changes: ~78 % of a direct 0.2 s run's steps
# are the rock ringing through the 5 us window before each jump (session 15's note). Seed 4 on
# the quartz centre of spike-targets-direct-sweep.yaml (its 5 us run is the reference: 4.56 mm at
# 0.2 s, 681 954 steps, 338 jumps, K / w0^2 6.21e4) with a 2 us window; ~30-40 min at one thread.
# Not run with the campaign (its runs share one binary and one window); planned for a free core.
# Written down before the run (session 16, 10:55 UTC): steps about half (0.45-0.65 of 681 954:
# the window's share falls from ~78 % by 3/5, the other steps stay), as many jumps within 20 %,
# and the crater inside the model's run-to-run noise (a 1 % shorter step moved K by +63 % in
# session 14): depth at 0.2 s 3-6 mm, K / w0^2 inside the fifteen settings' spread (5.3-7.5e4 so
# far) widened by that noise.
# Result (session 17, binary 7053f91, 67 min at one thread beside two to four other runs):
# 302 870 steps, 0.444 of the reference's (missed, just below 0.45: the window's steps fell by
# more than 3/5), 335 jumps against 338 (held); depth 3.15 mm at 0.1 s as the reference and 4.29
# mm at 0.2 s against 4.56 (held), 11.92 mm3 and 242 fragments against 12.77 / 259, K / w0^2
# 5.11e4 against 6.21e4 (inside the eight settings' 3.94-8.88e4: held). A 2 us window drills the
# same crater within the model's noise in 2.25x fewer steps.
sweep:
  name: sidobre-fast-forward-window
  base: .
  parameters:
    - key: fdem.time.fast_forward.window
      values: [2 us]
    - key: fdem.granite.seed
      values: [4]
    - key: fdem.granite.jet_target.location
      values: [quartz_center]
    - key: coupling.time.spike_peak
      values: [1 GPa]
    - key: coupling.time.spike_duration
      values: [1 us]
    - key: fdem.fracture.fill_width
      values: [fixed]
    - key: fdem.time.fast_forward.enabled
      values: [true]
    - key: fdem.fracture.fill_aperture
      values: [0.034e-6]
    - key: fdem.time.end_time
      values: [0.2]
    - key: fdem.output.vtu_interval
      values: [200e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
