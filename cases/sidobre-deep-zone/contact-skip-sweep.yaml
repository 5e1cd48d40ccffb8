# What fdem.contact.skip_apart saves (docs/fdem.md, Performance, "Skip switches"): the reflecting
# run of absorbing-probe-sweep.yaml (seed 4 on the quartz centre, DI 0.3, the 1 GPa / 1 us spike,
# w0 0.034 um, fill_width fixed, 100 us step by step) with the skip on (the default) and off,
# the two runs at once, one thread each, so they share the host's load. ~7 min per run.
# Written down before the runs (session 17, 13:20 UTC): the craters bitwise the same (crater.yaml
# identical; with the skip on, the probe's 2.0056 mm, 140 fragments, 3226 broken joints, since
# nothing else in the fdem code changed the physics since its binary); the contact kernel's time
# (run.log, "timing per kernel"; 47.6 % of the probe's wall) 20-40 % lower with the skip (38 % of the pair
# evaluations skipped in the test crater of ContactSkipApart; the touching pairs, which are
# never skipped, cost the most), the fdem stage's wall time 10-20 % lower (contact is ~40-48 % of a
# step in the campaign's profile).
# Result (a binary of cef476a's code built before the commit, so its manifests say
# a2a2c55-dirty; both runs at once beside the two campaign runs, 9.5 min each): the craters
# bitwise the same (crater.yaml, crater.csv and energy.csv identical, and crater.yaml
# identical to the probe's: held); the contact kernel 247.0 s against 268.7 s (8.1 % lower:
# missed, below 20 %), the fdem stage 554.9 s against 570.4 s (2.7 % lower: missed). Not
# because few pairs are apart: a probe of the first 40 us (counters in potential_contact, not
# committed) has 62.6 % of 362 M evaluations stop at the box test. In this phase joints break
# every few steps and each break forces a detection, which restarts every pair's limit, and a
# pair stopped at the box test costs only its gather and the test (contact-skip-ff-sweep.yaml
# measures the fast forward's quiet regime).
sweep:
  name: sidobre-contact-skip
  base: .
  parameters:
    - key: fdem.contact.skip_apart
      values: [true, false]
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
      values: [false]
    - key: fdem.time.early_stop.enabled
      values: [false]
    - key: fdem.fracture.fill_aperture
      values: [0.034e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
