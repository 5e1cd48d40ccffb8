# Benchmark nozzle of the jetting experiments (PHYSICS.md section 5): the cfd validation case.
#   cfd_bench cfd/cases/benchmark.yaml runs/cfd-bench/medium --jobs 2
nozzle:
  diameter: 1 mm
  bore_length: 2 mm
  chamber_pressure: 240 MPa
  back_pressure: 20 MPa
fluid:
  density: 1007 kg/m3
  viscosity: 1.0 mPa.s
cfd:
  standoffs: [2 mm, 3 mm, 4 mm, 5 mm, 6 mm, 8 mm, 10 mm, 12 mm]
  mesh: {level: medium}
  turbulence_model: kOmegaSST
  iterations: 3000
