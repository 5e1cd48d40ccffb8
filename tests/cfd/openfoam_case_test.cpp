// Case generation: mesh planning (progressions, level refinement), template substitution,
// and the `cfd:` block schema.
#include "cfd/openfoam_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cfd/cfd_settings.hpp"
#include "common/config.hpp"
#include "common/error.hpp"
#include "common/files.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

namespace {

common::NozzleSetting nozzle() { return {1e-3, 2e-3, 240e6, 20e6, 1007, 1.0e-3}; }

common::KeySpec root() {
  return common::KeySpec::map("", "test", {cfd::cfd_schema()});
}

cfd::CfdSettings parse(const std::string& yaml) {
  const auto cfg = common::Config::parse(yaml, "case.yaml", root());
  return cfd::parse_cfd_settings(cfg.root().map("cfd"));
}

std::string config_error(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

// The progression must fill the length exactly (sum of a geometric series) and start at h0.
TEST(OpenFoamCase, GeometricCellsFillTheLength) {
  for (double q : {1.0, 1.05, 1.08, 1.2}) {
    const double h0 = 3e-5, L = 7.5e-3;
    const auto g = cfd::geometric_cells(h0, q, L);
    const double m = g.n > 1 ? std::pow(g.grading, 1.0 / (g.n - 1)) : 1.0;
    double sum = 0, h = q == 1.0 ? L / g.n : h0;
    for (int i = 0; i < g.n; ++i, h *= m) sum += h;
    EXPECT_NEAR(sum, L, 1e-9 * L) << "q = " << q;
    if (q > 1) {
      EXPECT_NEAR(m, q, 0.05 * q) << "ratio drifted from the requested growth";
    }
  }
}

// Each level halves the cell size in both directions: 4x the cells of the core blocks.
TEST(OpenFoamCase, LevelsRefineByTwoInEachDirection) {
  cfd::CfdSettings s;
  s.standoffs = {3e-3};
  s.mesh_level = "coarse";
  const auto c = cfd::plan_mesh(nozzle(), s, 3e-3);
  s.mesh_level = "medium";
  const auto m = cfd::plan_mesh(nozzle(), s, 3e-3);
  EXPECT_EQ(m.n_core_r, 2 * c.n_core_r);
  EXPECT_EQ(m.n_gap_x, 2 * c.n_gap_x);
  EXPECT_EQ(m.n_bore_x, 2 * c.n_bore_x);
  EXPECT_GT(m.exit_plane_x, -m.bore_length / m.n_bore_x);  // inside the last bore cell layer
  EXPECT_LT(m.exit_plane_x, 0.0);
  EXPECT_GT(m.probe_x, m.standoff * (1 - 1.0 / m.n_gap_x));  // in the target-side cell layer
}

TEST(OpenFoamCase, WriteCaseFillsEveryPlaceholder) {
  cfd::CfdSettings s;
  const auto plan = cfd::plan_mesh(nozzle(), s, 4e-3);
  const fs::path dir = fs::temp_directory_path() / "jetgroove_cfd_case";
  fs::remove_all(dir);
  cfd::write_case(cfd::default_template_dir(), dir, cfd::case_substitutions(nozzle(), s, plan));
  for (const char* f : {"system/blockMeshDict", "system/controlDict", "0/p", "0/U", "constant/transportProperties"}) {
    const std::string text = common::read_file(dir / f);
    EXPECT_EQ(text.find('@'), std::string::npos) << f << " still has a placeholder";
  }
  // The inlet total pressure is dP/rho (kinematic), and nu = mu/rho.
  EXPECT_NE(common::read_file(dir / "0/p").find("218470.705"), std::string::npos);
  EXPECT_NE(common::read_file(dir / "constant/transportProperties").find("9.93048659"), std::string::npos);
}

TEST(OpenFoamCase, MissingPlaceholderValueIsAnInternalError) {
  cfd::CfdSettings s;
  auto subst = cfd::case_substitutions(nozzle(), s, cfd::plan_mesh(nozzle(), s, 3e-3));
  subst.erase("STANDOFF");
  EXPECT_THROW(cfd::write_case(cfd::default_template_dir(), fs::temp_directory_path() / "jetgroove_cfd_case2", subst),
               common::InternalError);
}

TEST(CfdSettings, DefaultsAndUnits) {
  const auto s = parse("cfd:\n  standoffs: [3 mm, 4 mm]\n  mesh: {level: fine}\n");
  ASSERT_EQ(s.standoffs.size(), 2u);
  EXPECT_DOUBLE_EQ(s.standoffs[1], 4e-3);
  EXPECT_EQ(s.cells_per_radius(), 4 * s.coarse_cells_per_radius);
  EXPECT_EQ(s.turbulence_model, "kOmegaSST");
  EXPECT_EQ(s.iterations, 3000);
}

TEST(CfdSettings, CrossFieldErrorsAreLocated) {
  EXPECT_NE(config_error("cfd:\n  mesh: {level: fine}\n").find("needs cfd.standoffs"), std::string::npos);
  const std::string unsorted = config_error("cfd:\n  standoffs: [4 mm, 3 mm]\n");
  EXPECT_NE(unsorted.find("case.yaml:2:"), std::string::npos) << unsorted;
  EXPECT_NE(unsorted.find("strictly increasing"), std::string::npos) << unsorted;
  EXPECT_NE(config_error("cfd:\n  source: import\n").find("import_file"), std::string::npos);
  EXPECT_NE(config_error("cfd:\n  standoffs: [3 mm]\n  turbulence_model: kEpsilon\n").find("realizableKE"),
            std::string::npos);
}

TEST(CfdSettings, ImportFileIsRelativeToTheCaseFile) {
  const auto cfg = common::Config::parse("cfd:\n  source: import\n  import_file: p.csv\n", "cases/demo/case.yaml", root());
  const auto s = cfd::parse_cfd_settings(cfg.root().map("cfd"));
  EXPECT_EQ(s.import_file, fs::path("cases/demo/p.csv"));
}
