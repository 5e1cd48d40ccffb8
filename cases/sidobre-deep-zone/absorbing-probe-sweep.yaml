# The rock's ringing with and without fdem.loads.absorbing (docs/fdem.md "Loads and
# constraints"): seed 4 on the quartz centre as in spike-targets-direct-sweep.yaml (DI 0.3, the
# 1 GPa / 1 us spike, w0 0.034 um, fill_width fixed), 100 us computed step by step (no fast
# forward, no early stop, so the ringing is followed to the end), with the four confined sides
# reflecting (as every run so far) or absorbing. ~5 min per run at one thread.
# Written down before the runs (session 16, 10:35 UTC): the spike's crater (~2 mm, 148 fragments
# by 3 us in session 11) is the same within the model's noise (depth within 0.3 mm), and the
# kinetic energy left ringing at 60-100 us (energy.csv) is at least 10x lower with the absorbing
# sides, since the waves the spike sends down and out reach the sides (10 mm away, ~2 us at c_p)
# many times over by then.
# Result (binary 0e967ee + the sweep log fix, 7 min per run): KE at 60-100 us 7.9e-5 J absorbing
# against 1.10e-3 J reflecting (13.9x lower: held); depth 1.72 against 2.01 mm (0.29 mm: held,
# just), 119 against 140 fragments, 2994 against 3226 broken joints; residual 0.29 / 0.23 %.
sweep:
  name: sidobre-absorbing-probe
  base: .
  parameters:
    - key: fdem.loads.absorbing
      values: ["[]", "[xmin, xmax, ymin, ymax]"]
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
