// Homogeneous Macro-granite block under the benchmark jet with the fracture-to-crater chain on
// (issue 6, acceptance 6): the committed benchmark boundary table
// (tests/regression/benchmark_nozzle/golden/boundary_table.h5) with its ramp shortened so the
// full jet acts within the test time; the block must develop a crater with removed fragments
// while the energy audit, removed energy included, stays below 2 %. The crater time series is
// printed (depth, width, volume). Longer runs: JETGROOVE_FDEM_CRATER_END=<s>, finer:
// JETGROOVE_FDEM_CRATER_H=<m>, with contact: JETGROOVE_FDEM_CRATER_CONTACT=1 (docs/fdem.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "common/files.hpp"
#include "coupling/table/boundary_table.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/model_builder.hpp"

namespace jetgroove::fdem {
namespace {

FdemSettings macro_block() {
  FdemSettings s;
  s.mesh.source = MeshSource::Box;
  s.mesh.box.domain = {{-3e-3, -3e-3, -3e-3}, {3e-3, 3e-3, 0}};
  s.mesh.box.refined = {{-1.6e-3, -1.6e-3, -1.6e-3}, {1.6e-3, 1.6e-3, 0}};
  const char* h_env = std::getenv("JETGROOVE_FDEM_CRATER_H");
  s.mesh.box.h_fine = h_env ? std::atof(h_env) : 0.3e-3;
  s.mesh.box.h_coarse = 1.0e-3;
  s.mesh.box.transition = 1e-3;
  s.mesh.has_fracturable_box = true;
  s.mesh.fracturable = s.mesh.box.refined;
  s.material = {2630.0, 67.3e9, 0.27, 0.1};  // Macro row of PHYSICS.md 4
  s.joints = {8.9e6, 22.9e6, 1.08, 0.1, 1.0, 10.0, 10.0};
  const char* end_env = std::getenv("JETGROOVE_FDEM_CRATER_END");
  s.end_time = end_env ? std::atof(end_env) : 4e-6;
  s.solver.audit_interval = 100;
  s.solver.audit_tolerance = 0.5;  // measured and asserted below instead of stopping the run
  s.solver.parallel_min = 1 << 28;  // one thread (results do not depend on it)
  s.equilibrium = {true, 0.0, 1e-6, 1e-4, 0.0};
  s.loads.has_confinement = true;
  s.loads.confinement = {20e6, 20e6, 20e6};
  s.loads.gravity = {0, 0, -9.81};
  s.loads.constraints = {{"zmin", "xyz"}};
  s.loads.jet = true;
  s.fracture_enabled = true;
  s.fracture.removal.policy = RemovalPolicy::Isolated;
  s.fracture.removal_interval = 100;
  s.output.crater_interval = 0.5e-6;
  s.contact = std::getenv("JETGROOVE_FDEM_CRATER_CONTACT") != nullptr;  // documented variant
  return s;
}

TEST(CraterBlock, MacroGraniteUnderTheBenchmarkJetLosesFragments) {
  coupling::BoundaryTable table = coupling::read_boundary_table(
      std::filesystem::path(JETGROOVE_SOURCE_DIR) / "tests/regression/benchmark_nozzle/golden/boundary_table.h5");
  table.time.t_ramp = 2e-6;  // the committed ramp is too slow for a test
  table.time.spike_factor = 0.0;
  const coupling::JetLoad jet = coupling::JetLoad::from_table(table);
  PressureField field = [&jet](const double* xyz, std::size_t n, double t, double* p) {
    jet.pressure_batch(xyz, n, t, p);
  };
  FdemSettings s = macro_block();
  const auto axis = jet.axis(0.0);
  s.crater.path_origin = {axis[0], axis[1], 0.0};
  const auto dir = std::filesystem::temp_directory_path() / "jetgroove_fdem_crater_block";
  std::filesystem::remove_all(dir);
  const TetMesh mesh = make_mesh(s.mesh);
  const RunResult r = run_model(s, build_model(s, mesh, field), dir);
  const std::string csv = common::read_file(dir / "crater.csv");
  std::printf("crater.csv:\n%s", csv.c_str());
  std::printf("crater.yaml:\n%s", common::read_file(dir / "crater.yaml").c_str());
  std::printf("max relative audit residual %.3e, final removed energy %.3e J\n",
              r.max_relative_residual, r.final_audit.removed);
  EXPECT_GT(r.final_audit.removed, 0.0) << "fragments must be removed";
  EXPECT_LT(r.max_relative_residual, 0.02);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jetgroove::fdem
