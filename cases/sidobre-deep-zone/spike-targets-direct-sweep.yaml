# Issue 11 point 1 by simulation, not extrapolation: spike-targets-sweep.yaml's fifteen settings
# (five seeds x three jet targets, DI 0.3, h 0.6 mm, the 1 GPa / 1 us water-hammer spike at first
# impact) jetted for the experiments' 0.2 s, at the closed-crack aperture w0 0.034 um with
# fdem.fracture.fill_width fixed (K ~ w0^2 holds there down to 0.375 um, docs/validation.md "What
# stops the rate falling below 0.75 um"), and fdem.time.fast_forward (docs/fdem.md "Fast
# forward") skipping the waits for the water (~1.5 h per drilling run at one thread, so the sweep
# spans sessions: re-invoke it, finished runs are cached and a cut one resumes from its newest
# checkpoint).
# Written down before the runs (session 14, 04:28 UTC), from session 11's extrapolation of the
# same settings at 3 um and 100 us (docs/validation.md, "The water-hammer spike at first
# impact", table at w0 0.034 um): every setting cratered, and after 0.2 s lies between a lower
# bound (the spike's crater dropped, drilling from 18.7 us: 2.60-3.65 mm) and an upper bound (the
# spike's crater kept, drilling from it at once: 4.36-5.41 mm), so all fifteen inside 2-6 mm.
# Per setting, lower / upper [mm]: seed 2 feldspar 2.71 / 4.47, quartz 3.05 / 4.69, boundary
# 3.35 / 5.20; seed 3 3.36 / 4.94, 3.01 / 4.65, 3.13 / 5.09; seed 4 2.70 / 4.36, 2.89 / 4.93,
# 3.65 / 5.41; seed 6 3.37 / 5.34, 3.09 / 4.68, 2.97 / 4.63; seed 7 2.60 / 4.46, 3.14 / 4.92,
# 3.44 / 5.13.
# Results (binary c099c77, ~70 min per run at one thread, two at a time;
# docs/analysis/direct_runs.py runs/sidobre-spike-targets-direct): seed 4 quartz 4.56 mm (inside
# its bounds), seed 6 quartz 5.05 mm (0.37 mm above; session 15, 07:50 UTC), seed 7 feldspar
# 4.19 mm (inside; 09:05 UTC), seed 7 quartz 3.82 mm (inside; 09:17 UTC); session 16: seed 3
# boundary 4.17 mm (inside; 11:27 UTC), seed 3 quartz 4.90 mm (0.25 mm above; 11:34 UTC);
# session 17: seed 4 boundary 4.11 mm (inside; 13:21 UTC), seed 6 feldspar 4.88 mm (inside;
# 13:33 UTC). Session 18 (a fresh machine: the run directories above were lost, their figures
# are in docs/validation.md; binary 5e928de, `--only` to run what fits in a session, finished
# runs kept with `docs/analysis/direct_runs.py RUNS/sidobre-spike-targets-direct --keep
# docs/data`): seed 3 feldspar 4.58 mm (inside; 17:35 UTC; the depth at 0.197 s: the early-stop
# fault fixed in 61b2cd5 held its last 3 ms, docs/validation.md). The rest on the fixed binary.
# Session 20 (61b2cd5): seed 2 feldspar 4.58 mm (0.11 mm above its upper bound; 23:49 UTC).
# Session 21: seed 2 boundary 4.64 mm (inside; 61b2cd5, resumed from 34.5 ms; 02:17 UTC). Seed 2
# quartz's session-20 run resumed into the resume fault fixed in 3a0c282 (jumped from 98 ms to
# 0.2 s, docs/validation.md): discarded, rerun from scratch on 3a0c282, whose uninterrupted
# runs are bitwise 61b2cd5's.
# Session 22 (3a0c282): seed 2 quartz 5.70 mm (1.01 mm above its upper bound, by a 1.07 mm burst
# at 0.178 s; 03:21 UTC), seed 4 feldspar 4.41 mm (0.05 mm above; 04:16 UTC), seed 6 boundary
# 4.19 mm (inside; 05:14 UTC). Session 23 (3a0c282): seed 7 boundary 4.61 mm (inside; resumed
# from 148.2 ms; 06:32 UTC), the last: all fifteen inside 2-6 mm, five above their upper bounds.
# Session 25: the eight settings of sessions 14-17, whose run directories were lost, rerun on
# binary e93a605 (fdem code differs from c099c77 by the end-time jump, the manifest's wall time, the
# absorbing boundary, off, and the contact skip, which moved the compiler's round-off), one thread,
# two at a time, first seed 6 and seed 7 on the quartz centre (the fifteen's deepest DI 0.3 run of
# sessions 14-17 and the shallowest of all fifteen), so that their figures come from kept data.
# Written before they end (12:45 UTC): each crater is the same to the first removal (1.08 us) and
# the spike's crater; round-off then parts the histories, so the recorded figure is reproduced as
# a sample of the same distribution, not to the digit: each ends inside 2-6 mm, within 0.6 mm of
# its recorded depth (seed 6 5.05 mm, seed 7 3.82 mm) and within +-20 % of its recorded volume
# (11.17, 10.98 mm3). The other six chained after them, one per core, likewise (recorded depth /
# volume: seed 3 quartz 4.90 mm / 12.60 mm3, seed 7 feldspar 4.19 / 12.30, seed 4 boundary 4.11 /
# 11.68, seed 6 feldspar 4.88 / 15.01, seed 3 boundary 4.17 / 12.56, seed 4 quartz 4.56 / 12.77);
# they span sessions (a cut run resumes from its newest checkpoint on the same binary).
# Results (session 25, binary e93a605): seed 6 quartz (13:37 UTC, 59 min) 4.31 mm, 0.74 mm below
# its recorded 5.05 mm (missed: outside 0.6 mm), 10.73 mm3 (-4 %, held), 196 fragments (203), inside
# 2-6 mm and inside its bounds (3.09 / 4.68); the same depth at 0.1 s (2.19 mm) and first removal
# (1.08 us): the two histories part after 0.1 s (docs/figures/direct_runs.png).
# Seed 7 quartz (13:45 UTC, 65 min) 3.94 mm, 0.12 mm above its recorded 3.82 mm (held), 10.86 mm3
# (-1 %, held), 220 fragments (224), inside its bounds (3.14 / 4.92); the same depth at 0.1 s
# (2.67 mm). Kept in docs/data/ (direct_runs.py --keep), so they stand for the recorded figures.
# Seed 3 quartz (15:11 UTC, 91 min, beside a CI run) 5.08 mm, 0.18 mm above its recorded 4.90 mm
# (held; 4.09 against 3.66 mm at 0.1 s), 12.83 mm3 (+2 %, held), 251 fragments (247), 0.43 mm
# above its upper bound 4.65 mm. Seed 6 feldspar (15:15 UTC, 91 min) 5.17 mm, 0.29 mm above its
# recorded 4.88 mm (held; 2.67 mm at 0.1 s as recorded), 15.49 mm3 (+3 %, held), 313 fragments
# (297), inside its bounds. Both kept. Seed 7 feldspar and seed 3 boundary cut at the session's
# end (31.2 and 0.03 ms, checkpointed); seed 4 boundary and seed 4 quartz not started.
# Session 26 (the same machine and binary, 15:22 UTC): seed 7 feldspar resumed from 31.2 ms and
# seed 3 boundary from 0.03 ms, seed 4 boundary and seed 4 quartz chained after them, one thread
# each, two at a time; the prediction above stands for all four.
# Results (session 26, e93a605): seed 7 feldspar (16:35 UTC, 78 min over both sessions) 4.19 mm,
# its recorded depth to the digit (held), 12.24 mm3 (-0.5 %, held), 239 fragments (241), the same
# depth at 0.1 s (2.25 mm); seed 3 boundary (16:40 UTC, 80 min) 5.09 mm, 0.92 mm above its recorded
# 4.17 mm (missed), 13.11 mm3 (+4 %, held), 257 fragments (249): it stood at 4.17 mm, the recorded
# end, at 0.1937 s and then burst by 0.93 mm within 1 us (two tets), to 0.002 mm above its upper
# bound 5.09 mm. Both kept.
# Seed 4 boundary (17:35 UTC, 62 min) 4.58 mm, 0.47 mm above its recorded 4.11 mm (held), 11.95 mm3
# (+2 %, held), 243 fragments (240), the same depth at 0.1 s (2.67 mm), inside its bounds. Kept.
# Seed 4 quartz (17:51 UTC, 71 min) 4.68 mm, 0.12 mm above its recorded 4.56 mm (held), 12.57 mm3
# (-2 %, held), 254 fragments (259), the same depth at 0.1 s (3.15 mm), inside its bounds. Kept: all
# fifteen now from kept data (direct_runs.py docs/data/sidobre-spike-targets-direct: 15 of 15 inside
# 2-6 mm, 3.94-5.70 mm); of the eight reruns six held the 0.6 mm prediction, two missed (-0.74,
# +0.92 mm); all eight held +-20 % in volume.
sweep:
  name: sidobre-spike-targets-direct
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [4, 6, 7, 7, 3, 3, 4, 6, 6, 7, 2, 2, 2, 3, 4]
      linked:
        - key: fdem.granite.jet_target.location
          values: [quartz_center, quartz_center, feldspar_center, quartz_center,
                   quartz_center, biotite_quartz_boundary, biotite_quartz_boundary,
                   feldspar_center, biotite_quartz_boundary, biotite_quartz_boundary,
                   feldspar_center, quartz_center, biotite_quartz_boundary,
                   feldspar_center, feldspar_center]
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
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
