# deep-5km: the benchmark jet and rock at 4-5 km depth: borehole (back) pressure 50 MPa and
# anisotropic confinement, horizontal stresses 125 MPa (PHYSICS.md section 5, deep conditions).
case:
  description: benchmark nozzle at 5 km (Pb 50 MPa, dP 220 MPa) on Sidobre granite under 125 MPa horizontal stress

nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 270 MPa   # the pump keeps dP = Pc - Pb = 220 MPa, as in the benchmark
  back_pressure: 50 MPa       # borehole fluid at ~5 km

fluid:
  density: 1020 kg/m3     # water at 50 MPa (bulk modulus ~2.2 GPa: +2.3 % over 1 atm)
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
  path: {kind: fixed}
  time: {ramp: 20 us}     # shortened rise (physical ~0.1 ms) so the simulated window shows cracking

fdem:
  mesh:
    source: box
    domain: [-8 mm, -8 mm, -7 mm, 8 mm, 8 mm, 0]
    h_coarse: 2 mm
    refined: [-3 mm, -3 mm, -3.5 mm, 3 mm, 3 mm, 0]
    h_fine: 0.4 mm          # ~12 tets across a 5 mm feldspar grain, ~4 across a 1.5 mm biotite grain
    transition: 1.5 mm
    fracturable: [-3 mm, -3 mm, -3.5 mm, 3 mm, 3 mm, 0]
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
    region: {center: [0, 0, -1.75 mm], size: [6 mm, 6 mm, 3.5 mm]}
    seed: 1
    defect_intensity: 0.3
    jet_target: {location: feldspar_center}
  time:
    end_time: 60 us
    early_stop: {enabled: true, window: 5 us, min_time: 20 us}   # as in sidobre-benchmark
  equilibrium:
    max_time: 100 us
  loads:
    constraints:
      - faces: zmin
    # sigma_x = sigma_y = 125 MPa (horizontal) on the sides; the rock under the bottom of the
    # hole carries the borehole pressure vertically (the top face sees Pb = 50 MPa), so the
    # base is confined at 50 MPa: anisotropic, horizontal / vertical = 2.5.
    confinement: [125 MPa, 125 MPa, 50 MPa]
    jet: true
  fracture:
    removal_policy: mobile    # as sidobre-benchmark (its case.yaml: why not `exposed`)
  contact: {enabled: true}    # Coulomb friction on broken compressed joints (docs/fdem.md)
  output:
    vtu_interval: 10 us
    crater_interval: 1 us
