schema_version: 1
stage: fdem
status: complete
cache_key: d3aae934b427e9e080007ca80d9298fd02b82e1418d19abf259813ada79f8ec3
inputs:
  boundary_table.h5: ee00edb29561bc270e187cd6aec7304cba0ef6fbbdc462778cb4fb65a361e548
outputs:
  crater.csv: crater.csv
  crater.yaml: crater.yaml
  crater_profile.csv: crater_profile.csv
  crater_surface.vtp: crater_surface.vtp
  energy.csv: energy.csv
  fdem.pvd: fdem.pvd
  fdem_joints.pvd: fdem_joints.pvd
  granite.yaml: granite.yaml
versions:
  compiler: gcc 12.2.0
  git_revision: e93a605
  gmsh: 4.8.0
  hdf5: 1.10.8
  jetgroove: 0.1.0
  vtk: 9.1.0
timings_s:
  total: 4246.0304165859998
notes:
  broken_joints: 3646
  early_stop_time_s: 0.1998316182
  equilibrium_steps: 7800
  fast_forward_jumps: 337
  fast_forward_skipped_s: 0.1978767655
  jet_axis_m: 0.0008942924154, -0.000244913762
  max_relative_energy_residual: 0.002309900618
  model_joints: 23199
  model_nodes: 46695
  model_tets: 16384
  steps: 672848
  surround: continuum
  surround_interface_joints: 1579
  surround_joints: 0
  surround_nodes: 1475
  surround_tets: 5079
  time_step: dt = 3.192603448e-09 s = 1 x min(element wave 1.387261401e-08 s, element mass 3.192603448e-09 s, joint penalty 4.292318749e-09 s); limited by element mass
defaults_used:
  - fdem.checkpoint
  - fdem.checkpoint.enabled
  - fdem.checkpoint.interval_steps
  - fdem.checkpoint.wall_interval
  - fdem.contact.candidates
  - fdem.contact.skip_apart
  - fdem.equilibrium.damping
  - fdem.equilibrium.enabled
  - fdem.equilibrium.ke_tolerance
  - fdem.equilibrium.min_time
  - fdem.fracture.aperture_threshold
  - fdem.fracture.buffer_factor
  - fdem.fracture.crack_pressure_factor
  - fdem.fracture.fill_length
  - fdem.fracture.fill_viscosity
  - fdem.fracture.min_free_fraction
  - fdem.fracture.normal_damping
  - fdem.fracture.normal_penalty_factor
  - fdem.fracture.profile_bins
  - fdem.fracture.removal_interval
  - fdem.fracture.tangential_penalty_factor
  - fdem.granite.jet_target.resolution
  - fdem.granite.jet_target.search_radius
  - fdem.joints.enabled
  - fdem.joints.normal_penalty_factor
  - fdem.joints.screen_interval
  - fdem.joints.tangential_penalty_factor
  - fdem.loads.absorbing
  - fdem.loads.constraints[0].components
  - fdem.loads.gravity
  - fdem.material.damping_ratio
  - fdem.mesh.min_quality
  - fdem.mesh.surround
  - fdem.output.fields
  - fdem.output.joints
  - fdem.output.prefix
  - fdem.time.audit_interval
  - fdem.time.audit_tolerance
  - fdem.time.fast_forward.min_jump
  - fdem.time.fast_forward.window
  - fdem.time.finite_check_interval
  - fdem.time.mass_damping
  - fdem.time.mass_scaling
  - fdem.time.safety_factor
  - fdem.time.thermo_interval
config: |
  case:
    description: stationary benchmark jet on Sidobre granite, deep 8 x 8 x 9 mm fracturable zone at h 0.6 mm, DI 0.3, feldspar centre
    name: sidobre-spike-targets-direct/seed-4_location-quartz_center_spike_peak-1_GPa_spike_duration-1_us_fill_width-fixed_enabled-true_fill_aperture-0.034e-6_end_time-0.2_vtu_interval-200e-6
  cfd:
    ambient_intensity: 5e-04  # default
    blowup_residual: 10  # default
    check_interval: 50  # default
    converged_window: 100  # default
    force_tolerance: 0.001  # default
    inlet_intensity: 0.05  # default
    iterations: 3000  # default
    mesh:
      axial_aspect: 2  # default
      coarse_cells_per_radius: 8  # default
      level: medium
      outer_radius: 10  # default
      radial_growth: 1.08  # default
      tip_radius: 2  # default
      wedge_angle: 1  # default
    openfoam_bin_dir: /usr/bin  # default
    openfoam_dir: /usr/share/openfoam  # default
    relaxation:
      U: 0.7  # default
      p: 0.3  # default
      turbulence: 0.7  # default
    require_convergence: true  # default
    residual_targets:
      U: 0.001  # default
      p: 1e-04  # default
      turbulence: 0.01  # default
    source: openfoam
    stagnation_tolerance: 0.001  # default
    standoffs: [0.003, 0.004, 0.006, 0.008, 0.01]
    turbulence_model: kOmegaSST  # default
  coupling:
    decay:
      default_core_length: 6.2  # default
      default_exponent: 2  # default
    fit_window: 3  # default
    maps:
      depths: [0, 0.005]  # default
      half_width: 0.004  # default
      resolution: 81  # default
      times: [4.9999999999999996e-05, 0.001]  # default
    path:
      heading: 0  # default
      kind: fixed
      start: [0, 0]  # default
    plots: true  # default
    shape: quadratic_force
    standoff: 0.003
    table:
      depth_range: 0.03  # default
      nr: 201  # default
      ns: 121  # default
    time:
      ramp: 1.9999999999999998e-05
      ramp_shape: linear  # default
      spike_duration: 1e-06
      spike_peak: 1e+09
      start: 0  # default
  fdem:
    checkpoint:
      enabled: true  # default
      interval_steps: 0  # default
      wall_interval: 600  # default
    contact:
      candidates: free_faces  # default
      enabled: true
      skip_apart: true  # default
    equilibrium:
      damping: 0  # default
      enabled: true  # default
      ke_tolerance: 1e-06  # default
      max_time: 9.999999999999999e-05
      min_time: 0  # default
    fracture:
      aperture_threshold: 0  # default
      buffer_factor: 0.1  # default
      crack_pressure_factor: 1  # default
      fill_aperture: 3.4e-08
      fill_length: hop  # default
      fill_viscosity: 0.001  # default
      fill_width: fixed
      min_free_fraction: 0.5  # default
      normal_damping: 0  # default
      normal_penalty_factor: 1  # default
      profile_bins: 40  # default
      removal_interval: 100  # default
      removal_policy: mobile
      tangential_penalty_factor: 10  # default
    granite:
      defect_intensity: 0.3
      jet_target:
        location: quartz_center
        resolution: 0  # default
        search_radius: 0  # default
      material_file: /work/main/cases/materials/sidobre.yaml
      region:
        center: [0, 0, -0.0045000000000000005]
        size: [0.008, 0.008, 0.009000000000000001]
      seed: 4
    joints:
      cohesion: 22900000
      enabled: true  # default
      g_ic: 0.1
      g_iic: 1
      normal_penalty_factor: 10  # default
      screen_interval: 0  # default
      tan_phi: 1.08
      tangential_penalty_factor: 10  # default
      tensile_strength: 8900000
    loads:
      absorbing: []  # default
      confinement: [2e+07, 2e+07, 2e+07]
      constraints:
        - components: xyz  # default
          faces: zmin
      gravity: [0, 0, -9.81]  # default
      jet: true
    material:
      damping_ratio: 0  # default
      density: 2630
      poisson_ratio: 0.27
      youngs_modulus: 6.73e+10
    mesh:
      domain: [-0.01, -0.01, -0.014, 0.01, 0.01, 0]
      fracturable: [-0.004, -0.004, -0.009000000000000001, 0.004, 0.004, 0]
      h_coarse: 0.0025
      h_fine: 6e-04
      min_quality: 0.05  # default
      refined: [-0.004, -0.004, -0.009000000000000001, 0.004, 0.004, 0]
      source: box
      surround: continuum  # default
      transition: 0.0015
    output:
      crater_interval: 1e-06
      fields: []  # default
      joints: true  # default
      prefix: fdem  # default
      vtu_interval: 2e-04
    time:
      audit_interval: 100  # default
      audit_tolerance: 0.02  # default
      early_stop:
        enabled: true
        min_time: 1.9999999999999998e-05
        window: 4.9999999999999996e-06
      end_time: 0.2
      fast_forward:
        enabled: true
        min_jump: 1e-06  # default
        window: 5e-06  # default
      finite_check_interval: 1  # default
      mass_damping: 0  # default
      mass_scaling: 1  # default
      safety_factor: 1  # default
      thermo_interval: 10  # default
  fluid:
    density: 1007
    viscosity: 0.001
  nozzle:
    back_pressure: 2e+07
    bore_length: 0.002
    chamber_pressure: 2.4e+08
    diameter: 0.001

