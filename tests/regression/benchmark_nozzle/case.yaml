# Golden case of `jetgroove regress` for the coupling stage: the benchmark nozzle (1 mm,
# 240 / 20 MPa) on the OpenFOAM profiles at 3 and 4 mm in input/pressure_profiles.h5.
nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 240 MPa
  back_pressure: 20 MPa

fluid:
  density: 1007 kg/m3
  viscosity: 1.0e-3 Pa.s

coupling:
  standoff: 3 mm
  shape: quadratic_force
  path:
    kind: fixed
  table:
    nr: 101
    ns: 61
  maps:
    times: [50 us, 1 ms]
    depths: [0, 5 mm]
    half_width: 4 mm
    resolution: 81
  plots: false
