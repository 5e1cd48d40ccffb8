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
  shape: quadratic
  path: {kind: fixed}
