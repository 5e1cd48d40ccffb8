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

// Centre stress of a radial pressure q(phi) over |phi| < a, by direct numerical integration of
// the point-load pair superposition, independent of the closed forms under test.
double centre_factor_numeric(double a, bool arc) {
  double num = 0.0, den = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double phi = -a + (i + 0.5) * 2 * a / n;
    const double q = arc ? std::cos(phi) : std::cos(phi) - std::cos(a);
    const double s = std::sin(phi), c = std::cos(phi);
    num += q * (c * c - 3 * s * s);  // horizontal centre stress of the pair along phi, per 2 dF / (pi D t)
    den += q * c;                    // vertical force of the pair's top load
  }
  return num / den;
}

TEST(Brazilian, CentreStressFactorOfTheLoadedArc) {
  // Hondros' centre stress for a uniform arc load: (2p/pi)(sin 2a - a) with P = 2 p R t sin a,
  // k = 0.92034 at 2a = 30 degrees; the arc jaw's q ~ cos(phi) is within 1e-3 of it there.
  // The integrals below are exact to ~1e-10 at n = 2e5 (midpoint rule).
  const double a15 = 15.0 * M_PI / 180.0;
  EXPECT_NEAR(centre_stress_factor(JawShape::Arc, a15), (std::sin(2 * a15) - a15) / std::sin(a15), 1e-3);
  for (double deg : {2.0, 10.0, 23.0, 30.0, 50.0}) {
    const double a = 0.5 * deg * M_PI / 180.0;
    EXPECT_NEAR(centre_stress_factor(JawShape::Arc, a), centre_factor_numeric(a, true), 1e-8) << deg;
    EXPECT_NEAR(centre_stress_factor(JawShape::Flat, a), centre_factor_numeric(a, false), 1e-8) << deg;
  }
  // Point load: the ISRM formula itself.
  EXPECT_NEAR(centre_stress_factor(JawShape::Arc, 1e-4), 1.0, 1e-7);
  EXPECT_NEAR(centre_stress_factor(JawShape::Flat, 1e-3), 1.0, 1e-6);
  EXPECT_EQ(centre_stress_factor(JawShape::Flat, 0.0), 1.0);
}

TEST(Brazilian, ContactHalfAngle) {
  BrazilianSpec s;
  s.diameter = 0.01;
  s.contact_width = 0.002;
  s.jaws = JawShape::Arc;  // fixed arc: sin a = w / D at any force
  EXPECT_NEAR(contact_half_angle(s, 10.0, 700.0), std::asin(0.2), 1e-15);
  s.jaws = JawShape::Flat;  // b^3 ~ P: w at P_ref, w / 2 at P_ref / 8
  EXPECT_NEAR(contact_half_angle(s, 700.0, 700.0), std::asin(0.2), 1e-12);
  EXPECT_NEAR(contact_half_angle(s, 87.5, 700.0), std::asin(0.1), 1e-12);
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
  EXPECT_EQ(s.jaws, JawShape::Flat);
  EXPECT_EQ(s.contact_mesh_size, 0.0);
  std::string bad = ok;
  bad.replace(bad.find("thickness: 5 mm"), 15, "thickness: 12 mm");
  const auto cfg2 = common::Config::parse(bad, "b.yaml", root);
  EXPECT_THROW(parse_brazilian(cfg2.root().map("brazilian")), common::ConfigError);
  std::string arc = ok;
  arc.replace(arc.find("mesh_size: 0.4 mm"), 17, "mesh_size: 0.4 mm, jaws: arc, contact_mesh_size: 0.2 mm");
  const auto cfg3 = common::Config::parse(arc, "b.yaml", root);
  const BrazilianSpec a = parse_brazilian(cfg3.root().map("brazilian"));
  EXPECT_EQ(a.jaws, JawShape::Arc);
  EXPECT_DOUBLE_EQ(a.contact_mesh_size, 2e-4);
  std::string coarse = ok;  // refinement coarser than the mesh
  coarse.replace(coarse.find("mesh_size: 0.4 mm"), 17, "mesh_size: 0.4 mm, contact_mesh_size: 0.5 mm");
  const auto cfg4 = common::Config::parse(coarse, "b.yaml", root);
  EXPECT_THROW(parse_brazilian(cfg4.root().map("brazilian")), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
