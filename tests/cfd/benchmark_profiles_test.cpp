// The committed benchmark profiles (tests/data/cfd/benchmark_profiles.h5: OpenFOAM, medium
// mesh, s = 3 and 4 mm, docs/validation.md) against the physics of PHYSICS.md section 2,
// and their CSV copy against the .h5.
#include <gtest/gtest.h>

#include <cmath>

#include "cfd/profile_import.hpp"
#include "cfd/profile_metrics.hpp"
#include "cfd/profiles/pressure_profiles.hpp"

using namespace jetgroove;

namespace {
const char* kH5 = "tests/data/cfd/benchmark_profiles.h5";
const char* kCsv = "tests/data/cfd/benchmark_profiles.csv";
}  // namespace

TEST(BenchmarkProfiles, MatchTheJetPhysics) {
  const auto set = cfd::read_profiles(kH5);
  const auto& n = set.nozzle;
  ASSERT_EQ(set.profiles.size(), 2u);
  EXPECT_EQ(set.source, "openfoam");
  for (const auto& pr : set.profiles) {
    SCOPED_TRACE(pr.standoff);
    EXPECT_EQ(pr.mesh_level, "medium");
    EXPECT_TRUE(pr.converged);
    // Inside the potential core: p0 - Pb = 0.88 .. 1.02 dP (issue 3, acceptance 1).
    const double p0 = cfd::stagnation_increment(pr, n.back_pressure) / n.driving_pressure();
    EXPECT_GT(p0, 0.88);
    EXPECT_LT(p0, 1.02);
    // Force balance within 3 % of the jet momentum flux (acceptance 1); the stored force is
    // the trapezoid of the stored points.
    EXPECT_NEAR(pr.force / pr.momentum_flux, 1.0, 0.03);
    EXPECT_NEAR(pr.force, cfd::force_integral(pr.r, pr.p, n.back_pressure), 1e-9 * pr.force);
    // Near the nozzle r_half ~ 0.6 d (PHYSICS.md 2); 15 % band for the reading of "~".
    EXPECT_NEAR(cfd::half_width(pr, n.back_pressure) / n.diameter, 0.6, 0.09);
    // Momentum flux ~ rho U^2 A with U the bulk exit velocity: 1.0 .. 1.05 for a 2 d bore.
    const double ratio = pr.momentum_flux / (n.density * pr.exit_velocity * pr.exit_velocity * n.exit_area());
    EXPECT_GT(ratio, 0.99);
    EXPECT_LT(ratio, 1.06);
  }
}

TEST(BenchmarkProfiles, CsvCopyHoldsTheSameProfiles) {
  const auto h5 = cfd::read_profiles(kH5);
  const auto csv = cfd::read_profile_file(kCsv, h5.nozzle);
  ASSERT_EQ(csv.profiles.size(), h5.profiles.size());
  for (std::size_t k = 0; k < h5.profiles.size(); ++k) {
    EXPECT_EQ(csv.profiles[k].standoff, h5.profiles[k].standoff);
    EXPECT_EQ(csv.profiles[k].r, h5.profiles[k].r);
    EXPECT_EQ(csv.profiles[k].p, h5.profiles[k].p);
  }
}
