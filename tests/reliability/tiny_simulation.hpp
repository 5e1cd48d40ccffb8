// A 6-tet elastic cube under a top pressure: the simulation whose checkpoints the bad-input
// catalogue corrupts (make_h5_bad_inputs writes them, bad_inputs_test reads them back).
#pragma once
#include "fdem/checkpoint.hpp"
#include "fdem/model_builder.hpp"
#include "tests/fdem/fdem_test_util.hpp"

namespace jetgroove::fdem::testing {

inline const CheckpointIdentity kTinyIdentity{"bad-inputs-case", ""};

inline Simulation tiny_simulation() {
  FdemSettings s;
  s.material = {2630.0, 67.3e9, 0.27, 0.0};
  s.jointed = false;
  s.solver.parallel_min = 1 << 28;
  s.loads.gravity = {0, 0, 0};
  s.loads.constraints = {{"zmin", "xyz"}};
  s.loads.pressures = {{"zmax", 1e6, {}, {}}};
  return Simulation(build_model(s, structured_box(1, 1, 1, 1e-3, 1e-3, 1e-3)), s.solver);
}

}  // namespace jetgroove::fdem::testing
