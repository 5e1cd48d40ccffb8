# sidobre-deep-zone: the stationary benchmark (cases/sidobre-benchmark) with a fracturable
# microstructure zone deeper and wider than the benchmark's crater (8 x 8 x 9 mm at h_fine 0.6 mm,
# domain 20 x 20 x 14 mm), so the zone floor does not bound the depth below 9 mm. Base of the
# issue-11 DI study (di-study-sweep.yaml) and the wetting probes (docs/validation.md).
case:
  description: stationary benchmark jet on Sidobre granite, deep 8 x 8 x 9 mm fracturable zone at h 0.6 mm, DI 0.3, feldspar centre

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
    domain: [-10 mm, -10 mm, -14 mm, 10 mm, 10 mm, 0]
    h_coarse: 2.5 mm
    refined: [-4 mm, -4 mm, -9 mm, 4 mm, 4 mm, 0]
    h_fine: 0.6 mm          # ~8 tets across a 5 mm feldspar grain, ~2.5 across a 1.5 mm biotite grain
    transition: 1.5 mm
    fracturable: [-4 mm, -4 mm, -9 mm, 4 mm, 4 mm, 0]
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
    region: {center: [0, 0, -4.5 mm], size: [8 mm, 8 mm, 9 mm]}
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
