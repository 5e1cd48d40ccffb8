# sidobre-benchmark: the stationary jetting benchmark of PHYSICS.md section 5 on the Sidobre
# granite microstructure (DI 0.3, jet on a feldspar centre). Base case of the sidobre-* sweeps.
case:
  description: stationary benchmark jet (1 mm, 240/20 MPa, standoff 3 mm) on Sidobre granite, DI 0.3, feldspar centre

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
    # Ends earlier once no joint broke and no fragment left for 5 us after the rise (issue 9,
    # point 5). Not triggered by 30 us in this case (joints still break, ~2 per us).
    early_stop: {enabled: true, window: 5 us, min_time: 20 us}
  equilibrium:
    max_time: 100 us
  loads:
    constraints:
      - faces: zmin
    confinement: [20 MPa, 20 MPa, 20 MPa]   # hydrostatic, sigma_b = sigma_c
    jet: true
  fracture:
    # Only fragments no longer held in their pit (half their boundary wetted surface, void or
    # open crack); `exposed` removed the whole fracturable zone as one embedded fragment.
    removal_policy: mobile
  contact: {enabled: true}    # Coulomb friction on broken compressed joints (docs/fdem.md)
  output:
    vtu_interval: 10 us
    crater_interval: 1 us
