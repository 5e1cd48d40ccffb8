# Issue 11 What-to-build 2 asks the DI study to span 0.05-0.95: di-study-sweep.yaml (session 4)
# stops at 0.50. This extends it to DI 0.70 and 0.95 on the same case (instant wetting, 60 us, the
# early stop), seeds 1 and 2, with DI 0.50 run again so the extension is compared on one binary
# (session 4's binary was da71225; the wide-gap rule and the contact speed-ups came since).
# ~15-20 min per run at one thread.
# Written down before the runs (session 16, 10:00 UTC), from the DI study's DI 0.50 rows (both
# seeds ran to the zone floor: 9.61 / 9.83 mm, 127.5 / 180.1 mm3, 1032 / 1340 fragments): every
# run at DI 0.50-0.95 ignites and runs to the zone floor (depth 9.4-9.9 mm), and the removed
# volume and fragment count grow with DI (seed means at 0.95 above those at 0.50).
# Results (session 16, 38 min at one thread): held. Depth 9.56-9.67 mm everywhere; volume seed
# means 148 / 487 / 464 mm3 at 0.50 / 0.70 / 0.95 (414-514 mm3 from 0.70 on: most of the 576 mm3
# zone), fragments 974-1361 / 3352-3653 / 3686-5457 (docs/validation.md, "DI study").
sweep:
  name: sidobre-di-high
  base: .
  parameters:
    - key: fdem.granite.seed
      values: [1, 2]
    - key: fdem.granite.defect_intensity
      values: [0.50, 0.70, 0.95]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, removed_tets, broken_joints, broken_flaw, end_time_s, early_stopped, fdem_wall_s, fdem_steps]
