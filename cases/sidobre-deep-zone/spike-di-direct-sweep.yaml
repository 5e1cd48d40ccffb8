# Issue 11 point 1, second part, by simulation: spike-di-seeds-sweep.yaml's six settings (DI 0.20
# and 0.25, seeds 2-4, feldspar centre, the 1 GPa / 1 us spike) jetted for the experiments' 0.2 s
# as spike-targets-direct-sweep.yaml does for DI 0.30 (w0 0.034 um, fdem.fracture.fill_width
# fixed, fdem.time.fast_forward), so each is paired with the same seed and target at DI 0.30
# there. ~1.5 h per run at one thread; re-invoke it to resume.
# Written down before the runs (session 15, 06:42 UTC), from session 11's extrapolation of the
# same settings at 3 um and 100 us (docs/validation.md, "The water-hammer spike at first
# impact": at 100 us DI 0.20-0.30 removed the same, 412-529 fragments): every run cratered and
# after 0.2 s lies inside its bounds, lower / upper [mm]: seed 2 DI 0.20 3.11 / 4.67, DI 0.25
# 2.78 / 4.86; seed 3 3.07 / 4.94, 2.84 / 4.42; seed 4 2.70 / 4.36, 2.84 / 4.53; and removes a
# volume within +-30 % of the same seed's DI 0.30 run: no marked difference in removal, so the
# point's "markedly less or no removal at DI 0.20 and 0.25" is not what this model does.
# Results (binary 5e928de, one thread; kept in docs/data/ with docs/analysis/direct_runs.py
# --keep): session 18, seed 3 DI 0.20 4.58 mm (inside its bounds; 17:15 UTC), 310 fragments and
# 1.01x the volume of seed 3's DI 0.30 run (4.58 mm, 310 fragments): the same removal, while 26 %
# fewer joints broke (2898 against 3903). Session 23 (binary 3a0c282): seed 2 DI 0.20 5.33 mm
# (0.66 mm above its upper bound, by a 1.08 mm burst at 0.158 s; 07:22 UTC), 318 fragments and
# 1.07x the volume of seed 2's DI 0.30 run (4.58 mm, 297 fragments), 16 % fewer broken joints.
# Session 24 (fresh machine: session 23's checkpoints lost; binary e93a605, whose fdem, coupling
# and cfd code is 3a0c282's), seed 4 DI 0.20 and seed 3 DI 0.25 rerun from scratch, two at a time.
# Written before they pass the cut points (09:55 UTC): each reproduces session 23's cut run
# bitwise (seed 4 DI 0.20 at 160.9 ms: 3.79 mm, 228 fragments, step 501 680; seed 3 DI 0.25 at
# 187.0 ms: 5.70 mm, 323 fragments, step 704 230); seed 4 DI 0.20 ends inside its bounds (3.79-4.36
# mm) with a volume within +-30 % of its DI 0.30 run (12.54 mm3) and fewer broken joints (3401);
# seed 3 DI 0.25 ends above its upper bound 4.42 mm (it was 5.70 mm at 187 ms) and below 6 mm.
# Results (session 24, one thread, two at a time): both passed the cut points as session 23's
# runs (seed 4 DI 0.20 3.79 mm and 228 fragments from 160.94 ms; seed 3 DI 0.25 5.70 mm and 323
# fragments at 187.0 ms: the same crater; bitwise not checkable, session 23's files are lost).
# Seed 4 DI 0.20 (11:01 UTC, 64 min): 4.41 mm, 0.05 mm above its upper bound (missed), 12.42 mm3,
# 0.99x its DI 0.30 run's volume (held), 248 fragments, 2728 broken joints, 20 % fewer (held).
# Seed 3 DI 0.25 (11:24 UTC, 89 min): 5.77 mm, above its upper bound and below 6 mm (held),
# 17.56 mm3, 1.21x (inside +-30 %, held), 348 fragments, 3843 broken joints (2 % fewer); its depth
# rose 3.09 -> 5.33 mm within 3.5 us at 0.129 s (32 tets), the largest burst of the kept runs.
# Seed 4 DI 0.25 (chained, 11:50 UTC, 52 min): 4.60 mm, 0.07 mm above its upper bound (missed),
# 12.99 mm3, 1.04x (held), 254 fragments, 3102 broken joints (9 % fewer). Seed 2 DI 0.25, chained,
# resumed at 57.2 ms on two threads once seed 4's ended (bitwise the same forces for 1 and 2
# threads, docs/fdem.md); written at 68 ms (11:55 UTC): ends inside 2-6 mm, with a volume within
# +-30 % of its DI 0.30 run's (14.48 mm3) and fewer broken joints (3836).
# Result (12:27 UTC, 63 min): 5.59 mm, 0.73 mm above its upper bound, by a 1.08 mm burst at 0.149 s
# (missed), 15.37 mm3, 1.06x (held), 319 fragments, 3762 broken joints, 2 % fewer (held).
sweep:
  name: sidobre-spike-di-direct
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [2, 3, 4]
    - key: fdem.granite.defect_intensity
      values: [0.2, 0.25]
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
