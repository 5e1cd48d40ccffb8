// Brazilian-disc set-up pieces: the strength formula against a hand calculation, the platen
// schedule (continuous, its velocity the derivative of its displacement), the block's checks.
#include "fdem/granite/brazilian_setup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

TEST(Brazilian, IndirectTensileStrength) {
  // 10 mm x 5 mm disc failing at 1 kN: 2 * 1000 / (pi * 0.01 * 0.005) = 12.732 MPa.
  EXPECT_NEAR(indirect_tensile_strength(1000.0, 0.010, 0.005), 12.7324e6, 1e2);
}

TEST(Brazilian, PlatenScheduleIsSmoothAndConsistent) {
  const BrazilianSpec s{0.01, 0.005, 0.05, 1e-4, 0.0, 2e-4, false};
  EXPECT_EQ(platen_displacement(s, 0.0), 0.0);
  EXPECT_EQ(platen_velocity(s, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(platen_velocity(s, 2e-4), 0.05);
  EXPECT_NEAR(platen_displacement(s, 3e-4), 0.05 * (3e-4 - 0.5e-4), 1e-15);
  // Central differences of the displacement reproduce the velocity (truncation O(dt^2 u''')).
  const double dt = 1e-8;
  for (double t = 5e-6; t < 3e-4; t += 1.7e-5) {
    const double num = (platen_displacement(s, t + dt) - platen_displacement(s, t - dt)) / (2 * dt);
    EXPECT_NEAR(num, platen_velocity(s, t), 1e-6 * s.platen_speed) << t;
  }
}

TEST(Brazilian, CushionStiffnessGivesTheContactWidth) {
  // Integrate the parabolic penetration k (delta - x^2 / 2R) over the contact |x| < b, with
  // delta = b^2 / 2R, numerically: the force must come back as the one the stiffness was made for.
  const double d = 0.01, t = 0.005, w = 1.2e-3, p = 700.0, r = d / 2, b = w / 2;
  const double k = cushion_stiffness(p, d, t, w);
  const double delta = b * b / (2 * r);
  double f = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = -b + (i + 0.5) * 2 * b / n;
    f += k * (delta - x * x / (2 * r)) * t * 2 * b / n;
  }
  EXPECT_NEAR(f, p, 1e-6 * p);
}

TEST(Brazilian, CentralThirdAndRateSensitivity) {
  EXPECT_TRUE(in_central_third(0.0, 0.0016, 0.01));
  EXPECT_FALSE(in_central_third(0.0, 0.0017, 0.01));
  EXPECT_FALSE(in_central_third(0.002, 0.0, 0.01));
  EXPECT_NEAR(rate_sensitivity(100.0, 97.0), 0.03, 1e-12);
}

TEST(Brazilian, BlockChecks) {
  const common::KeySpec root = common::KeySpec::map("", "test", {brazilian_schema()});
  const std::string ok = "brazilian: {diameter: 10 mm, thickness: 5 mm, platen_speed: 0.05 m/s, mesh_size: 0.4 mm}\n";
  const auto cfg = common::Config::parse(ok, "b.yaml", root);
  const BrazilianSpec s = parse_brazilian(cfg.root().map("brazilian"));
  EXPECT_DOUBLE_EQ(s.diameter, 0.01);
  EXPECT_DOUBLE_EQ(s.platen_speed, 0.05);
  EXPECT_DOUBLE_EQ(s.ramp_time, 1e-5);
  EXPECT_DOUBLE_EQ(s.contact_width, 0.01 / 8);    // 0: D / 8
  EXPECT_DOUBLE_EQ(s.max_displacement, 0.01 / 20);  // 0: D / 20
  EXPECT_TRUE(s.half_thickness);
  std::string bad = ok;
  bad.replace(bad.find("thickness: 5 mm"), 15, "thickness: 12 mm");
  const auto cfg2 = common::Config::parse(bad, "b.yaml", root);
  EXPECT_THROW(parse_brazilian(cfg2.root().map("brazilian")), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
