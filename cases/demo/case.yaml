# demo: the default case of `./jetgroove run`: the whole chain on a small block.
case:
  description: benchmark nozzle (1 mm, 240/20 MPa) on a small granite block, coarse CFD

nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 240 MPa
  back_pressure: 20 MPa

fluid:
  density: 1007 kg/m3
  viscosity: 1.0e-3 Pa.s

cfd:
  source: openfoam
  standoffs: [3 mm, 6 mm]
  mesh: {level: coarse}

coupling:
  standoff: 3 mm
  shape: quadratic_force
  path: {kind: fixed}
  time: {ramp: 5 us}   # demo: a fast rise so that 30 us of jetting shows cracking (physical ~0.1 ms)

fdem:
  mesh:
    source: box
    domain: [-4 mm, -4 mm, -4 mm, 4 mm, 4 mm, 0]
    h_coarse: 1 mm
    refined: [-1.5 mm, -1.5 mm, -2 mm, 1.5 mm, 1.5 mm, 0]
    h_fine: 0.4 mm
    transition: 1 mm
    fracturable: [-1.5 mm, -1.5 mm, -2 mm, 1.5 mm, 1.5 mm, 0]   # joints under the jet only
  material:            # Macro granite around the microstructure (PHYSICS.md section 4)
    density: 2630 kg/m3
    youngs_modulus: 67.3 GPa
    poisson_ratio: 0.27
  joints:
    tensile_strength: 8.9 MPa
    cohesion: 22.9 MPa
    tan_phi: 1.08
    g_ic: 0.1 N/m
    g_iic: 1 N/m
  granite:             # a small Sidobre microstructure block filling the fracturable zone
    material_file: ../materials/sidobre.yaml
    region: {center: [0, 0, -1 mm], size: [3 mm, 3 mm, 2 mm]}
    seed: 1
    defect_intensity: 0.3
    jet_target: {location: feldspar_center}
  time:
    end_time: 30 us
  equilibrium:
    max_time: 50 us
  loads:
    constraints:
      - faces: zmin
    confinement: [20 MPa, 20 MPa, 20 MPa]
    jet: true
  fracture:
    removal_policy: mobile    # only fragments free to leave (PHYSICS.md section 3, docs/fdem.md)
  contact: {enabled: true}    # Coulomb friction on broken compressed joints
