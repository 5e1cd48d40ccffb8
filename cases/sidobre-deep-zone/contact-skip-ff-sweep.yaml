# fdem.contact.skip_apart in the regime of the 0.2 s campaign (spike-targets-direct-sweep.yaml),
# where ~78 % of the steps are the fast forward's quiet windows: seed 4 on the quartz centre,
# DI 0.3, the 1 GPa / 1 us spike, w0 0.034 um, fill_width fixed, the fast forward on, 10 ms of
# jetting (the spike's crater and ~5 jumps), the skip on and off, the two runs at once.
# contact-skip-sweep.yaml measured the first 100 us step by step, where joints break every few
# steps and each break forces a detection that restarts the skip's limits: -8.1 % on contact.
# A probe of that run's first 40 us (session 17, counters in potential_contact, not committed):
# of 362 M pair evaluations 62.6 % stop at the box test, 32.8 % and 2.5 % at the two face-plane
# tests, 2.0 % reach the clipping.
# Written down before the runs (session 17, 14:05 UTC): craters bitwise the same; in the quiet
# windows few joints break, so the limits live longer: more than half of the evaluations
# skipped (run.log "contact pairs" line) and the contact kernel 15-35 % lower.
# Result (binary 5395c1e: the box test's skip only; 8 min per run beside three other runs): the
# craters bitwise the same (crater.yaml, energy.csv: held); 60.9 % of 575 M evaluations skipped
# (held), but the contact kernel only 6.9 % lower (202.5 s against 217.6 s; missed), the stage
# 3.2 % (464.2 s against 479.3 s): a pair stopped at the box test costs ~43 ns, the face-rejected
# and clipped ones the rest. The fast forward jumped once, from the spike's crater to 10 ms, so
# this too measured the step-by-step phase.
# Rerun with 83849a7 (the face test's rejections skipped too, by their face plane's clearance),
# written down before (session 17, 15:00 UTC): craters bitwise the same as above; more than 85 %
# of the evaluations skipped (the face tests stop 35 % of them in the probe); the contact kernel
# 20-40 % below the no-skip run's.
# Result (binary 83849a7, 10-12 min per run beside three other runs; the other kernels within
# 3 % of each other, so the load was even): skip on and off bitwise the same (crater.yaml,
# energy.csv), but not the same as 5395c1e's pair (missed): 203 against 201 fragments, 3211
# against 3210 broken joints, depth, width, volume and removed fragments identical; the code
# change moved the compiler's round-off (-march=native with FMA contraction), not the skip.
# 95.3 % of 582 M evaluations skipped (held); the contact kernel 211.2 s against 323.6 s
# (-34.7 %: held), the fdem stage 617.8 s against 726.3 s (-14.9 %).
sweep:
  name: sidobre-contact-skip-ff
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
      values: [true]
    - key: fdem.fracture.fill_aperture
      values: [0.034e-6]
    - key: fdem.time.end_time
      values: [10e-3]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
