# Issue 9 point 4(c) and issue 11 point 2 on the calibrated setting, whose depth is the rock's
# (not the benchmark's zone floor, bench/results/2026-12-23T1900-vm-benchmark-resolution-seeds.md):
# the crater depth against the element size of the fracturable zone (h_fine 0.7 / 0.6 / 0.5 mm)
# against wall time, for two seeds on the feldspar centre, with the keys of
# spike-targets-direct-sweep.yaml (DI 0.3, the 1 GPa / 1 us spike, w0 0.034 um under
# fill_width fixed, the fast forward) but 50 ms of jetting instead of 0.2 s, so that the finest
# level (cost ~ h^-4 at fixed simulated time: ~2x h 0.6's) fits in a session at one thread.
# Written down before the runs (session 18, 16:35 UTC), from the campaign's h 0.6 runs (seed 3
# feldspar centre at DI 0.20: 1.88 mm after the spike, 2.54 mm at 50 ms) and the rate law's h
# dependence (docs/validation.md, "Mesh-objective filling": the drilling rate goes roughly as
# h^-2 under the default fill_length hop): for each seed the depth at 50 ms grows as h falls
# (0.7 <= 0.6 <= 0.5 mm), with 0.5 mm 5-25 % deeper than 0.6 mm (the spike's crater, ~3/4 of the
# depth at 50 ms, changing less than the drilling); fdem wall time against h 0.6's: 0.4-0.7 at
# 0.7 mm, 1.7-2.5 at 0.5 mm. Table: docs/analysis/resolution_table.py RUNS/sidobre-resolution-direct
# --default 0.6e-3.
# Session 18: the first runs (binary 269a509) found a fault: at 0.7 and 0.6 mm the first jump (to
# the water's arrival, ~26 ms) is longer than the 24 ms left after it, and the early stop then
# held the spike's crater to 50 ms (1.57-1.74 mm); fixed in 61b2cd5 (docs/fdem.md "Fast
# forward"), and the runs redone on it. h 0.5 mm costs more than predicted: its water arrives at
# 15.3 ms (the finer crater drills sooner) and it steps at 69 steps/s against ~140 at 0.6 mm, so
# ~4x h 0.6's wall time to 50 ms, not 1.7-2.5x (missed); cut at 17 ms to fit the session, left
# for a session of its own (~2 h for both seeds at once).
# Results so far (61b2cd5, one thread; kept in docs/data/sidobre-resolution-direct): h 0.7 mm
# seed 3 1.96 mm (324 s, 52 646 steps, 16 jumps), seed 4 1.74 mm (436 s, 70 242 steps, 29
# jumps); h 0.6 mm seed 4 2.24 mm (2136 s, half of it beside a CI run; 162 590 steps, 69 jumps):
# deeper as h falls (held so far), +29 % from 0.7 to 0.6 mm on seed 4; tet-steps 3.8x h 0.7's
# (the wall-time ratio 4.9x is load-inflated; predicted 1.4-2.5x for 0.7 -> 0.6: missed). Seed 3
# at h 0.6 mm cut by SIGTERM at 41.9 ms, resumed in session 19: quiet since 41.9 ms, no wetting
# due before 50 ms, so the fast forward jumped to the end: 2.54 mm (2276 s over both sessions,
# 158 184 steps, 73 jumps), +30 % over its h 0.7 mm. Session 19, h 0.5 mm: seed 4 2.04 mm,
# 9.61 mm3 (6262 s: 2333 s at one thread, the rest at two; 517 584 steps, 220 jumps): shallower
# than at 0.6 mm (-9 %; predicted 5-25 % deeper: missed), because the depth at 50 ms is mostly
# the spike's crater (1.89 / 1.63 / 1.74 mm at 0.5 / 0.6 / 0.7 mm), which moves with h without a
# trend; the volume grows as h falls (6.84 / 7.49 / 9.61 mm3). Cost 5.1x h 0.6's tet-steps
# (predicted 1.7-2.5x: missed). Seed 3 at 0.5 mm did not finish: cut by SIGTERM at 34.7 ms
# (2.15 mm, 8.50 mm3, 319 fragments; checkpoint at step 356 964; binary 61b2cd5 resumes it, a
# build with other fdem code starts it again). Written before it ends: the default 0.6 mm stays
# on the front of the two-seed table if seed 3 ends deeper than 2.196 mm at 0.5 mm, and falls off
# it otherwise.
# Session 20: seed 3 at 0.5 mm resumed from 34.7 ms: 2.61 mm, 8.92 mm3, 336 fragments (10 170 s
# over sessions 19-20, one thread; 577 932 steps, 252 jumps): deeper than 2.196 mm, so the
# default stays on the front: depth error against the 0.5 mm mean (2.33 mm) 0.06 mm at 0.6 mm,
# 0.48 mm at 0.7 mm (standard errors 0.31-0.32 mm). Between the two finest levels seed 3
# +3 % (2.54 -> 2.61 mm), seed 4 -9 %, the mean -3 %; volume +16 % (mean 7.95 -> 9.26 mm3).
# bench/results/2026-12-24T2030-vm-benchmark-resolution-direct.md.
# Session 21: that jump to the end was a fault, not the physics: a resumed run whose first
# fast-forward check came before its first crater refresh saw no filling due (the time to it
# was not in the checkpoint; fixed in 3a0c282) and jumped to end_time. Seed 3 at h 0.6 mm's
# 2.54 mm is its depth at 41.9 ms; it reruns from scratch on 61b2cd5 (uninterrupted: the
# fault is in resume only). Written before it ends: it ends at >= 2.54 mm (the depth never
# falls), and the default stays on the front iff it ends below 3.37 mm (the 0.6 mm mean's error
# against the 0.5 mm mean, 2.325 mm, then stays below 0.7 mm's 0.48 mm).
# Result: 2.54 mm again (2.541 mm: the crater bottom did not move in the last 8 ms), 8.67 mm3
# (was 8.41), 199 fragments, 204 926 steps, 99 jumps, 2935 s beside another run; bitwise the cut
# run's crater rows up to 41.9 ms. Held; the default stays on the front (0.06 against 0.48 mm);
# between the two finest levels the volume now +15 % in the mean (8.08 -> 9.26 mm3).
sweep:
  name: sidobre-resolution-direct
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [3, 4]
    - key: fdem.mesh.h_fine
      values: [0.7 mm, 0.6 mm, 0.5 mm]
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
      values: [0.05]
    - key: fdem.output.vtu_interval
      values: [10e-3]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
