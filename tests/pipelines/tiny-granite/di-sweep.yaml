# DI 0.20 / 0.25 / 0.30 on the tiny granite case (acceptance 4 at CI size).
sweep:
  name: tiny-di
  base: case.yaml
  parameters:
    - key: fdem.granite.defect_intensity
      values: [0.20, 0.25, 0.30]
