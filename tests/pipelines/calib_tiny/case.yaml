# calib_tiny: the base case of the calibration test (issue 11, point 3). The tiny case with a
# small Sidobre microstructure (fine grains, so a 3 mm region holds dozens) whose maximum
# crater depth responds to the defect intensity within 5 us of jetting; seconds per run.
case:
  description: calibration test case, tiny granite block on imported profiles

nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 240 MPa
  back_pressure: 20 MPa

fluid:
  density: 1007 kg/m3
  viscosity: 1.0e-3 Pa.s

cfd:
  source: import
  import_file: ../../data/pipelines/benchmark_profiles_3_4mm.csv

coupling:
  standoff: 3 mm
  shape: quadratic_force
  table: {nr: 41, ns: 21}
  maps: {resolution: 21}
  path: {kind: fixed}
  time: {ramp: 4 us}   # 5 us of jetting: the block cracks (broken joints grow with DI) and craters

fdem:
  mesh:
    source: box
    domain: [-2 mm, -2 mm, -2 mm, 2 mm, 2 mm, 0]
    h_coarse: 1 mm
    refined: [-1.5 mm, -1.5 mm, -1.5 mm, 1.5 mm, 1.5 mm, 0]
    h_fine: 0.4 mm
    transition: 0.5 mm
    fracturable: [-1.5 mm, -1.5 mm, -1.5 mm, 1.5 mm, 1.5 mm, 0]
  material:
    density: 2630 kg/m3
    youngs_modulus: 67.3 GPa
    poisson_ratio: 0.27
  joints:
    tensile_strength: 8.9 MPa
    cohesion: 22.9 MPa
    tan_phi: 1.08
    g_ic: 0.1 N/m
    g_iic: 1 N/m
  granite:
    material_file: ../../../cases/materials/sidobre.yaml
    region: {center: [0, 0, -0.75 mm], size: [3 mm, 3 mm, 1.5 mm]}
    seed: 1
    defect_intensity: 0.3
    minerals:
      - {mineral: feldspar, fraction: 0.6, mean_size: 1.0 mm, min_size: 0.6 mm, max_size: 1.6 mm}
      - {mineral: quartz, fraction: 0.3, mean_size: 0.7 mm, min_size: 0.4 mm, max_size: 1.0 mm}
      - {mineral: biotite, fraction: 0.1, mean_size: 0.5 mm, min_size: 0.3 mm, max_size: 0.8 mm}
    jet_target: {location: explicit, x: 0, y: 0}
  time:
    end_time: 5 us
  equilibrium:
    max_time: 20 us
  loads:
    constraints:
      - faces: zmin
    confinement: [20 MPa, 20 MPa, 20 MPa]
    jet: true
  fracture:
    removal_policy: isolated
