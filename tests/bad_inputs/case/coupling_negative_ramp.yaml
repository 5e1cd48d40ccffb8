case:
  description: bad-input catalogue case
nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 240 MPa
  back_pressure: 20 MPa
fluid:
  density: 1007 kg/m3
  viscosity: 1.0e-3 Pa.s
cfd:
  standoffs: [3 mm]
coupling:
  standoff: 3 mm
  shape: quadratic
  time: {ramp: -1 ms}
  path: {kind: fixed}
