# Issue 11 point 2 / issue 9 point 4(c): the filling-limited crater (DI 0.3, seed 1, feldspar
# centre, w0 3 um, 100 us) at three element sizes of the fracturable zone under both crack
# filling rules: `hop` (each joint in 12 mu L^2 / (w^2 dp): the front's speed ~ 1 / h, and the
# drilling rate of session 8 went ~h^-2) and `distance` (a Poiseuille front from the crater faces,
# mesh-objective by construction: docs/fdem.md). What `distance` can fix is the filling's share
# of the mesh dependence; the fragments' size (single tets) is the mesh's under both.
# The first axis varies fastest: both rules at one size, then the next size.
sweep:
  name: sidobre-fill-length-resolution
  base: .
  parameters:
    - key: fdem.fracture.fill_length
      values: [distance, hop]
    - key: fdem.mesh.h_fine
      values: [0.7 mm, 0.6 mm, 0.5 mm]
    - key: fdem.fracture.fill_aperture
      values: [3e-6]
    - key: fdem.time.end_time
      values: [100e-6]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, broken_flaw, end_time_s, fdem_wall_s, fdem_steps]
