// Homogeneous Macro-granite block under the benchmark jet with the fracture-to-crater chain on
// (issue 6, acceptance 6): the committed benchmark boundary table
// (tests/regression/benchmark_nozzle/golden/boundary_table.h5) with its ramp shortened so the
// full jet acts within the test time; the block must develop a crater with removed fragments
// while the energy audit, removed energy included, stays below 2 %. The crater time series is
// printed (depth, width, volume). Longer runs: JETGROOVE_FDEM_CRATER_END=<s>, finer:
// JETGROOVE_FDEM_CRATER_H=<m>, larger fracturable zone: JETGROOVE_FDEM_CRATER_ZONE=<half width m>,
// without contact (the default has it): JETGROOVE_FDEM_CRATER_CONTACT=0 (docs/fdem.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/files.hpp"
#include "coupling/table/boundary_table.hpp"
#include "coupling/table/jet_load.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/run_model.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

FdemSettings macro_block() {
  const char* end_env = std::getenv("JETGROOVE_FDEM_CRATER_END");
  FdemSettings s = testing::macro_jet_block("JETGROOVE_FDEM_CRATER_H", end_env ? std::atof(end_env) : 4e-6);
  // Fracturable (and refined) zone: [-w, w]^2 x [-w, 0]; the default w = 1.6 mm bounds the
  // crater (docs/fdem.md, Crater); JETGROOVE_FDEM_CRATER_ZONE=<w m> enlarges it.
  if (const char* w_env = std::getenv("JETGROOVE_FDEM_CRATER_ZONE")) {
    const double w = std::atof(w_env);
    s.mesh.box.refined = {{-w, -w, -w}, {w, w, 0}};
    s.mesh.fracturable = s.mesh.box.refined;
  }
  s.fracture_enabled = true;
  s.fracture.removal.policy = RemovalPolicy::Isolated;
  s.fracture.removal_interval = 100;
  s.output.crater_interval = 0.5e-6;
  const char* contact = std::getenv("JETGROOVE_FDEM_CRATER_CONTACT");  // "0": without contact
  s.contact = !(contact && std::string(contact) == "0");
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
