// The crack symmetry metric (fdem/crack_symmetry.hpp) on prescribed damage fields over the
// joints of a structured block, against the continuum values of the same measures.
#include "fdem/crack_symmetry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "fdem/topology.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 0.1e-3;  // cube size of the structured mesh [m]
constexpr double kR = 1.0e-3;  // radius of the prescribed damage disc [m]

// 3 x 3 x 0.5 mm block centred on the z axis, top at z = 0, Kuhn tets of cube size kH.
Topology block() {
  TetMesh m = testing::structured_box(30, 30, 5, 3e-3, 3e-3, 0.5e-3);
  for (int32_t i = 0; i < m.node_count(); ++i) {
    m.x[3 * i] -= 1.5e-3;
    m.x[3 * i + 1] -= 1.5e-3;
    m.x[3 * i + 2] -= 0.5e-3;
  }
  return build_topology(m, {});
}

CrackSymmetrySpec spec() {
  CrackSymmetrySpec s;
  s.ring_width = kH;
  s.layer_depth = kH;
  return s;
}

// d = 1 on joints within kR of the axis (and with x > 0 if half), else 0.
std::vector<double> disc_damage(const Topology& t, bool half) {
  const std::vector<double> c = joint_centroids(t);
  std::vector<double> d(t.joint_count(), 0.0);
  for (int32_t j = 0; j < t.joint_count(); ++j)
    if (std::hypot(c[3 * j], c[3 * j + 1]) < kR && (!half || c[3 * j] > 0)) d[j] = 1.0;
  return d;
}

// A uniform disc: no offset, no harmonics, every sector's 90 % radius at sqrt(0.9) R (area
// fraction). Sampling tolerances: joint centroids lie on a grid of spacing ~h/2, so offsets and
// radii are good to ~h/2; harmonics of a disc of ~(2R/h)^2 cells to ~h/R.
TEST(CrackSymmetry, UniformDiscIsSymmetric) {
  const Topology t = block();
  const CrackSymmetry cs = crack_symmetry(t, disc_damage(t, false), spec());
  EXPECT_GT(cs.broken, 1000);
  EXPECT_LT(cs.measured.centroid_offset, 0.5 * kH);
  EXPECT_LT(cs.measured.harmonic[1], kH / kR);
  EXPECT_NEAR(cs.measured.harmonic[0], 1.0, 1e-12);
  for (double r : cs.measured.sector_radius) EXPECT_NEAR(r, std::sqrt(0.9) * kR, 0.5 * kH);
  EXPECT_LT(cs.measured.radius_spread, kH);
}

// A half disc: |m1| = 2 / pi and centroid offset 4 R / (3 pi) (continuum values; tolerance as
// above), half the sectors empty (spread = the full envelope radius). Its axisymmetrisation
// spreads the damage over every ring, so the reference is symmetric again.
TEST(CrackSymmetry, HalfDiscIsOneSidedAndItsAxisymmetrisationIsSymmetric) {
  const Topology t = block();
  const CrackSymmetry cs = crack_symmetry(t, disc_damage(t, true), spec());
  EXPECT_NEAR(cs.measured.harmonic[1], 2.0 / std::numbers::pi, kH / kR);
  EXPECT_NEAR(cs.measured.centroid_offset, 4.0 * kR / (3.0 * std::numbers::pi), 0.5 * kH);
  EXPECT_NEAR(cs.measured.radius_spread, std::sqrt(0.9) * kR, 0.5 * kH);
  EXPECT_LT(cs.axisymmetric.harmonic[1], kH / kR);
  EXPECT_LT(cs.axisymmetric.centroid_offset, 0.5 * kH);
  EXPECT_LT(cs.axisymmetric.radius_spread, kH);
}

TEST(CrackSymmetry, RejectsBadSpecAndSizes) {
  const Topology t = block();
  CrackSymmetrySpec s = spec();
  s.sectors = 1;
  EXPECT_THROW(crack_symmetry(t, disc_damage(t, false), s), common::ConfigError);
  s = spec();
  s.ring_width = 0.0;
  EXPECT_THROW(crack_symmetry(t, disc_damage(t, false), s), common::ConfigError);
  EXPECT_THROW(crack_symmetry(t, std::vector<double>(3, 0.0), spec()), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
