// End-to-end run of a real OpenFOAM case on a tiny mesh (labels cfd;openfoam): case
// generation, the four programs, extraction into pressure_profiles.h5, units and the force
// balance against the same run's jet momentum flux.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cfd/cfd_stage.hpp"
#include "cfd/profile_metrics.hpp"
#include "common/files.hpp"
#include "common/manifest.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;

TEST(OpenFoamRun, TinyJetEndToEnd) {
  const common::NozzleSetting n{1e-3, 2e-3, 240e6, 20e6, 1007, 1.0e-3};
  cfd::CfdSettings s;
  s.standoffs = {2e-3};
  s.mesh_level = "coarse";  // 8 cells across the nozzle radius, ~800 cells in all
  s.outer_radius = 5;
  s.iterations = 400;
  s.converged_window = 50;
  s.require_convergence = false;  // the extraction is checked either way; convergence is reported
  const fs::path dir = fs::temp_directory_path() / "jetgroove_cfd_openfoam_run";
  fs::remove_all(dir);
  cfd::run_cfd(n, s, dir, 1);

  const auto set = cfd::read_profiles(dir / "pressure_profiles.h5");
  ASSERT_EQ(set.profiles.size(), 1u);
  const cfd::Profile& pr = set.profiles[0];
  EXPECT_EQ(set.source, "openfoam");
  EXPECT_EQ(pr.mesh_level, "coarse");
  EXPECT_EQ(pr.openfoam_version.substr(0, 5), "v1912");
  EXPECT_GT(pr.cell_count, 500);
  EXPECT_TRUE(fs::exists(dir / "s_2mm" / "log.simpleFoam"));
  EXPECT_TRUE(fs::exists(dir / "s_2mm" / "residuals.csv"));

  // Geometry: r from the axis to the far-field radius 5 d. With the wedge correction the
  // last face centre sits half a cell inside it: R - r_n = w/2, and the centre spacing is
  // (w + w/q)/2 for the growth q = 1.08, so (R - r_n)/(r_n - r_n-1) = 0.519.
  EXPECT_EQ(pr.r.front(), 0.0);
  const std::size_t k = pr.r.size() - 1;
  EXPECT_NEAR((5e-3 - pr.r[k]) / (pr.r[k] - pr.r[k - 1]), 0.519, 0.01);
  // Units: absolute Pa. Far from the jet the wall sees Pb (within 1 % of dP); inside the
  // potential core (s = 2 d) the increment is Cv^2 dP .. dP (PHYSICS.md 2: Cv 0.95-0.98,
  // and the axis total pressure cannot exceed the inlet's: 2 % margin for discretisation).
  EXPECT_NEAR(pr.p.back(), n.back_pressure, 0.01 * n.driving_pressure());
  const double p0 = cfd::stagnation_increment(pr, n.back_pressure) / n.driving_pressure();
  EXPECT_GT(p0, 0.88);
  EXPECT_LT(p0, 1.02);
  // Exit flow: ideal speed 661 m/s; a straight bore fed by a total-pressure inlet loses
  // little: Cv and Cd between 0.9 and 1.
  EXPECT_GT(pr.cv, 0.9);
  EXPECT_LT(pr.cv, 1.0);
  EXPECT_GT(pr.cd, 0.9);
  EXPECT_LE(pr.cd, pr.cv * 1.001);  // bulk velocity <= momentum velocity for any profile
  EXPECT_NEAR(pr.mass_flow, n.density * n.exit_area() * pr.exit_velocity, 1e-9 * pr.mass_flow);
  // Force balance: the target force equals the jet momentum flux measured at the nozzle
  // exit of the same run, within the 3 % of the acceptance criterion (issue 3).
  EXPECT_NEAR(pr.force / pr.momentum_flux, 1.0, 0.03);
  EXPECT_NEAR(pr.force, cfd::force_integral(pr.r, pr.p, n.back_pressure), 1e-9 * pr.force);

  const auto m = common::Manifest::read(dir);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->versions.at("openfoam").substr(0, 5), "v1912");
  EXPECT_GT(m->timings_s.at("s_2mm.simpleFoam"), 0.0);
}
