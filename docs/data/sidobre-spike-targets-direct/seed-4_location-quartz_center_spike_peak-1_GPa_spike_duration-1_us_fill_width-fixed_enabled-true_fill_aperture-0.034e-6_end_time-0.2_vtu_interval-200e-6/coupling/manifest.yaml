schema_version: 1
stage: coupling
status: complete
cache_key: 76472fe0688cb2ed81f63b1cdf5a89cee3ce53e927d77a23c5b1219947f9d10c
inputs:
  cfd/pressure_profiles.h5: 9a4c2f5d74430db3c79e82c87866cae05d522cb5a20e1c833d6c16f6bf351555
outputs:
  boundary_table: boundary_table.h5
  fits: fits.csv
  maps/map_t00_d00.vti: maps/map_t00_d00.vti
  maps/map_t00_d01.vti: maps/map_t00_d01.vti
  maps/map_t01_d00.vti: maps/map_t01_d00.vti
  maps/map_t01_d01.vti: maps/map_t01_d01.vti
  plots/decay.png: plots/decay.png
  plots/profile_s000.png: plots/profile_s000.png
  plots/profile_s001.png: plots/profile_s001.png
  plots/profile_s002.png: plots/profile_s002.png
  plots/profile_s003.png: plots/profile_s003.png
  plots/profile_s004.png: plots/profile_s004.png
  plots/width.png: plots/width.png
versions:
  compiler: gcc 12.2.0
  eigen: 3.4.0
  git_revision: e93a605
  hdf5: 1.10.8
  jetgroove: 0.1.0
  vtk: 9.1.0
timings_s:
  fit_and_table: 0.0021337370000000001
  read: 0.0026475549999999998
  write: 4.8277860099999996
notes:
  decay: x_c and n fitted
  decay_law: p_core = 218189653.4 Pa, x_c = 0.006882076973 m, n = 2.204328135
  profiles_source: openfoam
  table_force_error_s0: 0.0009218430088
  table_force_error_s1: 0.0007588968546
  table_force_error_s2: 1.097841832e-05
  table_force_error_s3: 0.0001524585544
  table_force_error_s4: 6.193846536e-05
  width_law: w_core = 0.001000966467 m, m = 1.110432421 (fitted)
defaults_used:
  - coupling.decay
  - coupling.decay.default_core_length
  - coupling.decay.default_exponent
  - coupling.fit_window
  - coupling.maps
  - coupling.maps.depths
  - coupling.maps.half_width
  - coupling.maps.resolution
  - coupling.maps.times
  - coupling.path.heading
  - coupling.path.start
  - coupling.plots
  - coupling.table
  - coupling.table.depth_range
  - coupling.table.nr
  - coupling.table.ns
  - coupling.time.ramp_shape
  - coupling.time.start
config: |
  coupling:
    standoff: 0.0030000000000000001  # m
    shape: quadratic_force
    fit_window: 3
    decay:
      x_c_default: 0.0062000000000000006  # m
      n_default: 2
    time:
      start: 0  # s
      stop: .inf  # s
      ramp: 1.9999999999999998e-05  # s
      ramp_shape: linear
      spike_peak: 1000000000  # Pa
      spike_duration: 9.9999999999999995e-07  # s
    path:
      kind: fixed
      x0: 0
      y0: 0
      vx: 0
      vy: 0
      centre: [0, 0]
      radius: 0
      omega: 0  # rad/s
      phase0: 0  # rad
    table:
      nr: 201
      ns: 121
      depth_range: 0.029999999999999999  # m
      r_max: 0  # m, 0 = automatic
    maps:
      times: [4.9999999999999996e-05, 0.001]  # s
      depths: [0, 0.0050000000000000001]  # m
      half_width: 0.0040000000000000001  # m
      resolution: 81
    plots: true

