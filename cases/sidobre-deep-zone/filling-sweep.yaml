# Issue 11: finite crack filling (fdem.fracture.fill_aperture w0: a crack the water reaches is
# wetted after 12 mu L^2 / (w^2 dp), w = max(w0, its opening); 0, the default, wets it at once).
# Session 6 (the first five runs): seed 1 (the case's), DI 0.3: with w0 1 um no crack is wetted
# by 120 us; with 3 um the crater starts at 52 us and deepens steadily instead of running away;
# DI 0.2 at 3 um drills alike, and so do seeds 2 and 3 at DI 0.3. Session 7 (the other ten):
# w0 4.24 and 2.12 um (x sqrt 2, / sqrt 2 of 3 um: filling x2 faster, x2 slower), seeds 4 and 5,
# the quartz-centre target (seeds 1 and 2), the biotite-quartz boundary (seed 2: seed 1 has
# none on its top surface) and DI 0.1, 0.25, 0.5, for the filling-limited drilling law
# (docs/analysis/filling_rate_law.py; docs/validation.md, "Filling-limited drilling law").
sweep:
  name: sidobre-filling
  base: .
  parameters:
    - key: fdem.fracture.fill_aperture
      values: [1e-6, 3e-6, 3e-6, 3e-6, 3e-6, 4.24e-6, 2.12e-6, 3e-6, 3e-6, 3e-6, 3e-6, 3e-6, 3e-6, 3e-6, 3e-6]
      linked:
        - key: fdem.time.end_time
          values: [120e-6, 150e-6, 100e-6, 100e-6, 100e-6, 75e-6, 300e-6, 100e-6, 100e-6, 100e-6, 100e-6, 100e-6, 100e-6, 100e-6, 100e-6]
        - key: fdem.granite.defect_intensity
          values: [0.3, 0.3, 0.2, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.1, 0.25, 0.5]
        - key: fdem.granite.seed
          values: [1, 1, 1, 2, 3, 1, 1, 4, 5, 1, 2, 2, 1, 1, 1]
        - key: fdem.granite.jet_target.location
          values: [feldspar_center, feldspar_center, feldspar_center, feldspar_center, feldspar_center,
                   feldspar_center, feldspar_center, feldspar_center, feldspar_center, quartz_center,
                   quartz_center, biotite_quartz_boundary, feldspar_center, feldspar_center,
                   feldspar_center]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s]
