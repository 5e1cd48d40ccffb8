# sidobre-confinement: hydrostatic pressure cell at sigma_c = sigma_b = 15, 20, 25 MPa: the
# confining stress on the block's sides and base and the back pressure Pb of the water (top
# face, crater, nozzle exit) move together; Pc moves with them so the driving pressure stays
# dP = 220 MPa (the same jet). Each Pb is its own nozzle setting, so each runs its own CFD.
sweep:
  name: sidobre-confinement
  base: ../sidobre-benchmark
  parameters:
    - key: nozzle.back_pressure
      values: [15 MPa, 20 MPa, 25 MPa]
      linked:
        - key: nozzle.chamber_pressure
          values: [235 MPa, 240 MPa, 245 MPa]
        - key: fdem.loads.confinement
          values: ["[15 MPa, 15 MPa, 15 MPa]", "[20 MPa, 20 MPa, 20 MPa]", "[25 MPa, 25 MPa, 25 MPa]"]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints]
