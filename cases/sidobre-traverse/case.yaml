# sidobre-traverse: the benchmark nozzle and rock with the jet traversing at 157 mm/s (20 RPM
# at 75 mm radius) over 5 mm along +x. Base case of sidobre-traverse/sweep.yaml (start points).
case:
  description: benchmark jet traversing 5 mm at 157 mm/s over Sidobre granite, DI 0.3, start on a feldspar centre

nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 240 MPa
  back_pressure: 20 MPa

fluid:
  density: 1007 kg/m3     # water at 20 MPa
  viscosity: 1.0e-3 Pa.s

cfd:
  source: openfoam
  # The crater floor sees effective standoffs 3 mm + depth: profiles up to 10 mm cover a
  # crater of ~7 mm (the table extrapolates self-similarly beyond the last row).
  standoffs: [3 mm, 4 mm, 6 mm, 8 mm, 10 mm]
  mesh: {level: medium}   # p0 and r_half within 1 % of the fine mesh (docs/validation.md, CFD)

coupling:
  standoff: 3 mm          # the model's standoff (the experiments used 4 mm)
  shape: quadratic_force  # the required form (PHYSICS.md section 2)
  # Straight traverse: at 157 mm/s the jet is quasi-steady (PHYSICS.md section 2). The path
  # starts at (0, 0); the granite jet target shifts it onto the chosen start location.
  path: {kind: line, start: [0, 0], heading: 0, speed: 157 mm/s}
  time: {ramp: 0.1 ms}    # the physical rise

fdem:
  mesh:
    source: box
    domain: [-12 mm, -8 mm, -7 mm, 12 mm, 8 mm, 0]
    h_coarse: 2 mm
    refined: [-6.5 mm, -3 mm, -3.5 mm, 6.5 mm, 3 mm, 0]   # the 5 mm path from near x = 0, with margins
    h_fine: 0.4 mm          # ~12 tets across a 5 mm feldspar grain, ~4 across a 1.5 mm biotite grain
    transition: 1.5 mm
    fracturable: [-6.5 mm, -3 mm, -3.5 mm, 6.5 mm, 3 mm, 0]
  material:                 # Macro block = sidobre.yaml `macro` row (checked by the granite block)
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
    material_file: ../materials/sidobre.yaml
    region: {center: [0, 0, -1.75 mm], size: [13 mm, 6 mm, 3.5 mm]}
    seed: 1
    defect_intensity: 0.3
    jet_target: {location: feldspar_center}
  time:
    end_time: 32 ms         # 5 mm at 157 mm/s (31.8 ms) after the jet arrives
    # No early stop (sidobre-benchmark's): a quiet window does not end a moving jet's cutting.
  equilibrium:
    max_time: 100 us
  loads:
    constraints:
      - faces: zmin
    confinement: [20 MPa, 20 MPa, 20 MPa]   # hydrostatic, sigma_b = sigma_c
    jet: true
  fracture:
    removal_policy: mobile    # as sidobre-benchmark (its case.yaml: why not `exposed`)
  contact: {enabled: true}    # Coulomb friction on broken compressed joints (docs/fdem.md)
  output:
    vtu_interval: 1 ms
    crater_interval: 10 us
