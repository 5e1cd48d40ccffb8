# Two standoffs (3 and 4 mm, the imported profiles' range) on the tiny granite case.
sweep:
  name: tiny-standoff
  base: case.yaml
  parameters:
    - key: coupling.standoff
      values: [3 mm, 4 mm]
