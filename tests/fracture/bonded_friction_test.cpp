// Friction across a paired broken joint (bonded_friction.hpp) against hand-computed values:
// the normal force is the joint's compression penalty, stick replays the tangential penalty,
// slip caps at mu sigma_n and dissipates mu N times the slip, an open joint is force-free,
// and the forces balance (zero net force on the 6 nodes).
#include "fdem/fracture/bonded_friction.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jetgroove::fdem {
namespace {

constexpr double kL = 1e-3;  // face leg [m]

// Face A in z = 0 (normal +z towards B), face B its copy moved by (sx, sy, dz) [m].
void joint_x(double sx, double sy, double dz, double x[18]) {
  const double a[9] = {0, 0, 0, kL, 0, 0, 0, kL, 0};
  for (int i = 0; i < 9; ++i) x[i] = a[i];
  for (int i = 0; i < 3; ++i) {
    x[9 + 3 * i] = a[3 * i] + sx;
    x[9 + 3 * i + 1] = a[3 * i + 1] + sy;
    x[9 + 3 * i + 2] = a[3 * i + 2] + dz;
  }
}

BondedFace face() {
  BondedFace b;
  b.joint = 0;
  for (int k = 0; k < 6; ++k) b.nodes[k] = k;
  b.kn = 1e15;  // [Pa/m]
  b.kt = 2e15;
  b.mu = 0.5;
  return b;
}

double sum(const double f[18], int d, bool face_b) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) s += f[(face_b ? 9 : 0) + 3 * i + d];
  return s;
}

TEST(BondedFriction, StickSlipAndOpenAgainstHandValues) {
  // Tolerances: the gaps are differences of ~1e-3 m coordinates (ulp 2e-19 m), so slips of
  // 1e-11 m carry ~2e-8 relative round-off: 1e-6 relative on slip-driven values, 1e-12 else.
  const BondedFace b = face();
  const double area = 0.5 * kL * kL, dz = -1e-9, sigma = b.kn * 1e-9;
  double x[18], f[18], anchor[9];
  joint_x(0, 0, dz, x);
  bonded_slip(x, anchor);  // anchored at zero slip
  BondedEval e = bonded_friction(x, b, anchor, f);
  EXPECT_TRUE(e.touching);
  EXPECT_FALSE(e.open);
  EXPECT_NEAR(e.normal_force, sigma * area, 1e-12 * sigma * area);
  EXPECT_EQ(sum(f, 0, true), 0.0);  // no slip, no tangential force; normal stays with the joint
  // Stick: slip 1e-11 m, traction kt s = 2e4 Pa < mu sigma = 5e5 Pa, on B against the slip.
  joint_x(1e-11, 0, dz, x);
  e = bonded_friction(x, b, anchor, f);
  EXPECT_FALSE(e.slipping);
  EXPECT_NEAR(sum(f, 0, true), -b.kt * 1e-11 * area, 1e-6 * b.kt * 1e-11 * area);
  EXPECT_NEAR(sum(f, 0, false), -sum(f, 0, true), 1e-25);
  EXPECT_EQ(e.dissipated, 0.0);
  // Slip: 1e-9 m more; the trial traction kt (1.01e-9) exceeds the cap mu sigma.
  joint_x(1.01e-9, 0, dz, x);
  e = bonded_friction(x, b, anchor, f);
  const double cap = b.mu * sigma, trial = b.kt * 1.01e-9;
  EXPECT_TRUE(e.slipping);
  EXPECT_NEAR(sum(f, 0, true), -cap * area, 1e-12 * cap * area);
  EXPECT_NEAR(e.dissipated, area * cap * (trial - cap) / b.kt, 1e-6 * area * cap * (trial - cap) / b.kt);
  // Back by the elastic part only: the force unloads to zero at the new anchor.
  joint_x(1.01e-9 - cap / b.kt, 0, dz, x);
  e = bonded_friction(x, b, anchor, f);
  EXPECT_NEAR(sum(f, 0, true), 0.0, 1e-9 * cap * area);
  // Open: no force, the anchor follows the slip.
  joint_x(3e-9, 0, 1e-12, x);
  e = bonded_friction(x, b, anchor, f);
  EXPECT_TRUE(e.open);
  EXPECT_FALSE(e.touching);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(f[i], 0.0);
  EXPECT_NEAR(anchor[0], 3e-9, 1e-6 * 3e-9);
  EXPECT_TRUE(bonded_open(x));
  joint_x(3e-9, 0, 0.0, x);
  EXPECT_FALSE(bonded_open(x));  // touching with zero force is not open: stays paired
}

}  // namespace
}  // namespace jetgroove::fdem
