# The demo at DI 0.20, 0.25, 0.30: a demo-sized version of sidobre-di (minutes, not hours),
# used to check that the local pool and the emitted Snakemake workflow agree.
sweep:
  name: demo-di
  base: case.yaml
  parameters:
    - key: fdem.granite.defect_intensity
      values: [0.20, 0.25, 0.30]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw]
