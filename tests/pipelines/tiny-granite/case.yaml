# tiny-granite: the tiny case with a small Sidobre microstructure block; base of the DI and
# standoff sweeps that compare the local pool with the emitted Snakemake workflow (seconds each).
case:
  description: tiny case with a small microstructure block, imported benchmark-nozzle profiles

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
  time: {ramp: 1 us}   # full load within the few microseconds simulated, so joints break

fdem:
  mesh:
    source: box
    domain: [-2 mm, -2 mm, -2 mm, 2 mm, 2 mm, 0]
    h_coarse: 0.8 mm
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
    jet_target: {location: feldspar_center}
  time:
    end_time: 4 us
  equilibrium:
    max_time: 20 us
  loads:
    constraints:
      - faces: zmin
    confinement: [20 MPa, 20 MPa, 20 MPa]
    jet: true
  fracture:
    removal_policy: isolated
