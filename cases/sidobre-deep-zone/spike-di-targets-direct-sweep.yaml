# Issue 11 point 1, second part, on the other twelve settings of the fifteen:
# spike-di-direct-sweep.yaml ran DI 0.20 and 0.25 on the feldspar centre of seeds 2-4 only; this
# sweep runs them on every
# other seed and target of spike-targets-direct-sweep.yaml (seeds 2, 3, 4 on the quartz centre
# and the biotite-quartz boundary; seeds 6, 7 on all three targets), each paired with the same
# seed and target at DI 0.30 there (the same spike, w0 0.034 um, fill_width fixed, fast forward,
# 0.2 s). 24 runs, ~60-120 min each at one thread, so it spans sessions: re-invoke it with
# `--only` (finished runs are cached, a cut one resumes from its newest checkpoint).
# Compare: `docs/analysis/direct_runs.py RUNS/sidobre-spike-di-targets-direct
# docs/data/sidobre-spike-targets-direct --reference-di 0.3`.
# Written down before the runs (session 26, 15:23 UTC), from the six runs of
# spike-di-direct-sweep.yaml (0.99-1.21x the volume of their DI 0.30 partners, 2-26 % fewer broken
# joints, all inside 2-6 mm): every run craters, ends inside 2-6 mm with fragments removed,
# removes a volume within +-30 % of its DI 0.30 partner's and breaks fewer joints than it: the
# model cracks less at lower DI and removes about the same, on every target, not "markedly less
# or no removal".
# Session 26 (binary e93a605, one thread): seed 6 feldspar DI 0.20 from 17:36 UTC and seed 2
# quartz DI 0.20 from 17:53, cut at the session's end at 93.3 and 45.8 ms (checkpointed).
sweep:
  name: sidobre-spike-di-targets-direct
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [6, 2, 3, 7, 4, 6, 7, 3, 2, 4, 6, 7]
      linked:
        - key: fdem.granite.jet_target.location
          values: [feldspar_center, quartz_center, biotite_quartz_boundary, quartz_center,
                   biotite_quartz_boundary, quartz_center, feldspar_center, quartz_center,
                   biotite_quartz_boundary, quartz_center, biotite_quartz_boundary,
                   biotite_quartz_boundary]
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
