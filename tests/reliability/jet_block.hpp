// The small jointed Macro-granite block under the committed benchmark jet that the
// reliability tests share (checkpoint/restart, stability): 454 tets, 312 joints, joints break
// and fragments go within ~800 steps of the loading phase.
#pragma once
#include <cstdlib>
#include <filesystem>

#include "coupling/table/boundary_table.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/model_builder.hpp"
#include "tests/fdem/fdem_test_util.hpp"

namespace jetgroove::fdem::testing {

// The benchmark table (Pc 240 MPa, Pb 20 MPa) with a short ramp; dp_scale multiplies the jet
// increment and back_pressure replaces Pb when > 0 (extreme-condition tests). One instance
// per distinct (dp_scale, back_pressure) call site: keep the returned object alive.
inline coupling::JetLoad make_jet(double dp_scale = 1.0, double back_pressure = 0.0) {
  coupling::BoundaryTable t = coupling::read_boundary_table(
      std::filesystem::path(JETGROOVE_SOURCE_DIR) / "tests/regression/benchmark_nozzle/golden/boundary_table.h5");
  t.time.t_ramp = 0.5e-6;
  t.time.spike_factor = 0.0;
  for (double& v : t.dp) v *= dp_scale;
  if (back_pressure > 0.0) t.back_pressure = back_pressure;
  return coupling::JetLoad::from_table(t);
}

inline const coupling::JetLoad& jet() {
  static const coupling::JetLoad j = make_jet();
  return j;
}

inline FdemSettings block() {
  FdemSettings s = macro_jet_block("JETGROOVE_RELIABILITY_H", 1.5e-6);
  s.mesh.box.domain = {{-1.5e-3, -1.5e-3, -1.5e-3}, {1.5e-3, 1.5e-3, 0}};
  s.mesh.box.refined = {{-0.8e-3, -0.8e-3, -0.8e-3}, {0.8e-3, 0.8e-3, 0}};
  if (!std::getenv("JETGROOVE_RELIABILITY_H")) s.mesh.box.h_fine = 0.4e-3;
  s.mesh.box.h_coarse = 0.8e-3;
  s.mesh.box.transition = 0.4e-3;
  s.mesh.fracturable = s.mesh.box.refined;
  s.fracture_enabled = true;
  s.fracture.removal.policy = RemovalPolicy::Isolated;
  s.fracture.removal_interval = 20;
  s.output.crater_interval = 0.1e-6;
  s.output.vtu_interval = 0.5e-6;
  s.solver.finite_check_interval = 1;
  const auto axis = jet().axis(0.0);
  s.crater.path_origin = {axis[0], axis[1], 0.0};
  return s;
}

// The block's model with the jet j (default: the benchmark jet).
inline Model block_model(const FdemSettings& s, const coupling::JetLoad& jl = jet()) {
  const coupling::JetLoad* j = &jl;
  PressureField field = [j](const double* xyz, std::size_t n, double t, double* p) { j->pressure_batch(xyz, n, t, p); };
  return build_model(s, make_mesh(s.mesh), field);
}

}  // namespace jetgroove::fdem::testing
