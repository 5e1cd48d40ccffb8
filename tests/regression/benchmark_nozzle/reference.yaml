# Golden set of `jetgroove regress` (written by --update-golden; review the diff).
# A value passes when |run - golden| <= atol + rtol |golden| (atol in SI units).
schema: jetgroove.regression
schema_version: 1
description: "benchmark nozzle (1 mm, 240/20 MPa), synthetic PHYSICS.md profiles at 3 and 4 mm, force-matched quadratic, fixed jet"
created_with:
  - "compiler gcc 12.2.0"
  - "eigen 3.4.0"
  - "git_revision 821f738"
  - "hdf5 1.10.8"
  - "jetgroove 0.1.0"
  - "vtk 9.1.0"
tolerances:
  profile_increment: {atol: 50000, rtol: 0.001}  # Pa: p - Pb at every profile point
  fit_p0: {atol: 0, rtol: 0.001}  # Pa: fitted peak increment per standoff
  fit_width: {atol: 1e-06, rtol: 0.001}  # m: fitted width per standoff
  fit_exponent: {atol: 0, rtol: 0.001}  # -: fitted shape exponent per standoff
  decay_p_core: {atol: 0, rtol: 0.001}  # Pa: core peak of the decay law
  decay_x_c: {atol: 1e-06, rtol: 0.001}  # m: core length of the decay law
  decay_n: {atol: 0, rtol: 0.001}  # -: decay exponent
  table_increment: {atol: 50000, rtol: 0.001}  # Pa: boundary-table dp(r, s)
  map_pressure: {atol: 50000, rtol: 0.001}  # Pa: absolute pressure per map pixel
  map_force: {atol: 0, rtol: 0.001}  # N: total jet force over a map
  map_centre: {atol: 1e-05, rtol: 0}  # m: centre of pressure (x, y) of a map
  map_peak: {atol: 0, rtol: 0.001}  # Pa: peak increment of a map
  map_peak_location: {atol: 2e-05, rtol: 0}  # m: (x, y) of the peak of a map
