// Kinematics of the 6-node joint element: rigid motions give no force, opening is objective
// under finite rotation, the 3-point rule integrates the penalty energy exactly, action equals
// reaction, a hinge beyond the wide gap breaks its last point with its energy dissipated, the
// strength pre-check is conservative, and bad materials are rejected.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "common/error.hpp"
#include "fdem/joints/joint_element.hpp"
#include "tests/fdem_joints/joint_rig.hpp"

using namespace jetgroove::fdem;
using jetgroove::fdem::test::JointRig;
using jetgroove::fdem::test::Mat3;
using jetgroove::fdem::test::Vec3;

namespace {

using X18 = std::array<double, 18>;

// Rotates all 6 nodes rigidly by r about the point c and shifts them by t.
X18 rigid_motion(const X18& x, const Mat3& r, const Vec3& c, const Vec3& t) {
  X18 y{};
  for (int i = 0; i < 6; ++i) {
    const Vec3 rel = {x[3 * i] - c[0], x[3 * i + 1] - c[1], x[3 * i + 2] - c[2]};
    const Vec3 v = test::mat_vec(r, rel);
    for (int k = 0; k < 3; ++k) y[3 * i + k] = v[k] + c[k] + t[k];
  }
  return y;
}

double max_abs(const X18& f) {
  double m = 0.0;
  for (double v : f) m = std::max(m, std::abs(v));
  return m;
}

struct Eval {
  X18 f{};
  JointEval ev{0.0, 0.0};
  JointPointState st[kJointPoints];
};

Eval evaluate(const X18& x, double h, const JointProps& p, const JointPointState* st0) {
  Eval e;
  std::copy(st0, st0 + kJointPoints, e.st);
  joint_forces(x.data(), h, p, e.st, e.f.data(), &e.ev);
  return e;
}

const JointPointState kIntact3[kJointPoints] = {kIntactJointPoint, kIntactJointPoint,
                                                kIntactJointPoint};
constexpr double kH = 5e-4;  // [m]

const std::vector<Mat3>& rotations() {
  static const std::vector<Mat3> r = {
      test::rotation({1, 0, 0}, std::acos(-1.0) / 2), test::rotation({0, 1, 1}, std::acos(-1.0)),
      test::rotation({-0.2, 0.7, 0.4}, 2.3), test::rotation({0.9, 0.1, -0.3}, 0.01)};
  return r;
}

}  // namespace

// A rigidly moved intact (or softening) joint has no gap, hence exactly no force, whatever the
// finite rotation: the gaps are measured between current node pairs, not in a reference frame.
TEST(JointElement, RigidMotionGivesZeroForce) {
  const JointProps p = test::macro_props();
  const JointRig rig;
  const X18 x0 = rig.positions(Vec3{0, 0, 0});
  const double f_ref = p.tensile_strength * rig.area();  // force at the tensile strength [N]
  const JointPointState softening[kJointPoints] = {
      {0.4, 22e6, JointStatus::Softening, FailureMode::Tensile}, kIntactJointPoint,
      kIntactJointPoint};
  for (const Mat3& r : rotations()) {
    const X18 x = rigid_motion(x0, r, {0.01, -0.02, 0.3}, {1.5, 0.2, -0.7});
    for (const JointPointState* st : {kIntact3, softening}) {
      const Eval e = evaluate(x, kH, p, st);
      EXPECT_LE(max_abs(e.f), 1e-10 * f_ref);
      EXPECT_LE(e.ev.elastic_energy, 1e-20 * f_ref * kH);
      EXPECT_EQ(e.st[0].damage, st[0].damage);
    }
  }
}

// Objectivity: an opened and slipped joint (below and past the peak, unequal penalties so that
// a wrong normal/tangential split would change the forces) rotated rigidly gives the rotated
// forces, the same energy and the same damage, to 1e-10 relative.
TEST(JointElement, OpeningIsObjectiveUnderFiniteRotation) {
  JointProps p = test::macro_props();
  p.tangential_penalty = 0.4 * p.normal_penalty;
  JointRig rig;
  rig.shift = {0, 0, 0};  // coordinates ~L keep the gap round-off at ~1e-12 relative
  const double dn_peak = p.tensile_strength * kH / p.normal_penalty;
  const double dt_peak = p.cohesion * kH / p.tangential_penalty;
  for (double scale : {0.5, 1.3}) {  // elastic; softening
    const X18 x0 = rig.positions({Vec3{0.3 * dt_peak * scale, 0.1 * dt_peak, 0.9 * dn_peak * scale},
                                  Vec3{0.2 * dt_peak, -0.1 * dt_peak, 0.5 * dn_peak * scale},
                                  Vec3{0.3 * dt_peak, 0.0, 0.8 * dn_peak * scale}});
    const Eval e0 = evaluate(x0, kH, p, kIntact3);
    ASSERT_GT(max_abs(e0.f), 0.0);
    for (const Mat3& r : rotations()) {
      // No big translation here: gaps ~1e-8 m are differences of coordinates, so coordinates
      // ~0.3 m would bring 3e-9 relative round-off; ~1e-3 m keeps it at ~1e-11.
      const Eval e = evaluate(rigid_motion(x0, r, {2e-4, 1e-4, 0}, {1e-4, -2e-4, 3e-4}), kH, p,
                              kIntact3);
      for (int i = 0; i < 6; ++i) {
        const Vec3 fr = test::mat_vec(r, {e0.f[3 * i], e0.f[3 * i + 1], e0.f[3 * i + 2]});
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.f[3 * i + k], fr[k], 1e-10 * max_abs(e0.f));
      }
      EXPECT_NEAR(e.ev.elastic_energy, e0.ev.elastic_energy, 1e-10 * e0.ev.elastic_energy);
      for (int g = 0; g < kJointPoints; ++g) {
        EXPECT_NEAR(e.st[g].damage, e0.st[g].damage, 1e-10);
        EXPECT_EQ(e.st[g].status, e0.st[g].status);
      }
    }
    EXPECT_EQ(e0.st[0].status, scale > 1 ? JointStatus::Softening : JointStatus::Intact);
  }
}

// Opening held while the joint turns by 180 degrees in 180 steps about an in-plane axis (where a
// frame fixed at the start would see the opening turn into slip, then into closure): the
// normal traction stays k_n dn, the slip traction stays zero, nothing is damaged.
TEST(JointElement, OpeningHeldThroughLargeRotation) {
  JointProps p = test::macro_props();
  p.tangential_penalty = 0.4 * p.normal_penalty;
  JointRig rig;
  rig.shift = {0, 0, 0};
  const double dn = 0.9 * p.tensile_strength * kH / p.normal_penalty;
  const X18 x0 = rig.positions(Vec3{0, 0, dn});
  JointPointState st[kJointPoints] = {kIntactJointPoint, kIntactJointPoint, kIntactJointPoint};
  const Vec3 axis = rig.local_to_global({1, 0.5, 0});
  for (int i = 0; i <= 180; ++i) {
    const Mat3 r = test::rotation(axis, std::acos(-1.0) * i / 180);
    const X18 x = rigid_motion(x0, r, {3e-4, 3e-4, 0}, {0, 0, 0});
    X18 f{};
    JointEval ev{0.0, 0.0};
    joint_forces(x.data(), kH, p, st, f.data(), &ev);
    const Vec3 n = test::mat_vec(r, rig.normal());
    Vec3 fb{0, 0, 0};
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 3; ++k) fb[k] += f[9 + 3 * a + k];
    const double fn = fb[0] * n[0] + fb[1] * n[1] + fb[2] * n[2];
    const Vec3 ft = {fb[0] - fn * n[0], fb[1] - fn * n[1], fb[2] - fn * n[2]};
    const double f0 = 0.9 * p.tensile_strength * rig.area();
    EXPECT_NEAR(-fn, f0, 1e-10 * f0) << "step " << i;
    EXPECT_LE(std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]), 1e-10 * f0);
    EXPECT_EQ(ev.dissipated, 0.0);
  }
  for (const auto& s : st) EXPECT_EQ(s.status, JointStatus::Intact);
}

// For a linear normal gap g_i at the node pairs, the stored energy is (k_n/2) * integral of
// g^2 = (k_n/2)(A/12) g^T M g, M = [2 1 1; 1 2 1; 1 1 2], and the normal nodal forces on face B
// are -(k_n A/12) M g: the 3-point rule is exact for this quadratic energy. The tolerance
// covers the tilt of the mid-surface, O((g/L)^2) = 1e-10.
TEST(JointElement, ThreePointRuleIntegratesPenaltyExactly) {
  const JointProps p = test::feldspar_props();
  JointRig rig;
  rig.shift = {0, 0, 0};
  const double kn = p.normal_penalty / kH;
  const double dn_peak = p.tensile_strength / kn;
  const double gp[3] = {0.5 * dn_peak, 0.95 * dn_peak, 0.1 * dn_peak};  // all below the peak
  const Eval e = evaluate(rig.positions({Vec3{0, 0, gp[0]}, Vec3{0, 0, gp[1]}, Vec3{0, 0, gp[2]}}),
                          kH, p, kIntact3);
  const double a = rig.area();
  double mg[3], gmg = 0.0;
  for (int i = 0; i < 3; ++i) {
    mg[i] = gp[0] + gp[1] + gp[2] + gp[i];
    gmg += gp[i] * mg[i];
  }
  EXPECT_NEAR(e.ev.elastic_energy, 0.5 * kn * a / 12 * gmg, 1e-9 * e.ev.elastic_energy);
  const Vec3 n = rig.normal();
  for (int i = 0; i < 3; ++i) {
    const double fn = e.f[9 + 3 * i] * n[0] + e.f[9 + 3 * i + 1] * n[1] + e.f[9 + 3 * i + 2] * n[2];
    EXPECT_NEAR(fn, -kn * a / 12 * mg[i], 1e-9 * kn * a * dn_peak);
  }
  for (int g2 = 0; g2 < kJointPoints; ++g2) EXPECT_EQ(e.st[g2].status, JointStatus::Intact);
}

// Action equals reaction pair by pair (the joint force on node i is minus that on node 3+i),
// so the joint never creates net force, in every regime.
TEST(JointElement, ForcesOnFacesAreOpposite) {
  const JointProps p = test::macro_props();
  const JointRig rig;
  const double dn_peak = p.tensile_strength * kH / p.normal_penalty;
  for (double s : {0.3, 1.5, 40.0}) {
    const X18 x = rig.positions({Vec3{s * dn_peak, -0.5 * s * dn_peak, s * dn_peak},
                                 Vec3{0, 0.2 * s * dn_peak, -s * dn_peak},
                                 Vec3{0.7 * s * dn_peak, 0, 0.1 * s * dn_peak}});
    const Eval e = evaluate(x, kH, p, kIntact3);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(e.f[i], -e.f[9 + i]);
  }
}

// Wide-gap rule: a joint hinging about its one intact point (points 1, 2 broken; node pairs 1, 2
// opened by G, pair 0 closed by G / 2 so point 0 stays at zero opening, a uniform slip below the
// shear peak on all pairs) keeps point 0 intact while G is under kWideGapFraction h, and breaks
// it beyond; the shear energy point 0 stored (the broken law keeps none in slip) is dissipated,
// so elastic + dissipated equals what the law gives point 0 at that gap. Expectations from the
// frame and the point law of this header.
TEST(JointElement, HingeBeyondTheWideGapBreaksItsLastPoint) {
  const JointProps p = test::macro_props();
  const JointRig rig;
  const double dt_peak = p.cohesion * kH / p.tangential_penalty;
  const JointPointState hinge[kJointPoints] = {
      kIntactJointPoint, {1.0, 0.0, JointStatus::Broken, FailureMode::Tensile},
      {1.0, 0.0, JointStatus::Broken, FailureMode::Tensile}};
  for (double frac : {0.5, 2.0}) {
    const double G = frac * kWideGapFraction * kH, s = 0.3 * dt_peak;
    const X18 x = rig.positions({Vec3{s, 0, -0.5 * G}, Vec3{s, 0, G}, Vec3{s, 0, G}});
    const Eval e = evaluate(x, kH, p, hinge);
    const JointFrame fr = joint_frame(x.data());
    double dt[3];
    const double dn = joint_point_gap(fr, 0, dt);
    const double dt2 = dt[0] * dt[0] + dt[1] * dt[1] + dt[2] * dt[2];
    const JointLawParams q = joint_law_params(p, kH);
    const double wa = fr.area / kJointPoints;
    const double psi_intact = wa * joint_point_law(q, dn, dt2, 0.0, 0.0).psi;
    ASSERT_GT(psi_intact, 0.0);
    EXPECT_EQ(e.st[1].status, JointStatus::Broken);
    EXPECT_EQ(e.st[2].status, JointStatus::Broken);
    if (frac < 1.0) {
      EXPECT_EQ(e.st[0].status, JointStatus::Intact) << "G = " << G;
      EXPECT_EQ(e.ev.dissipated, 0.0);
      EXPECT_NEAR(e.ev.elastic_energy, psi_intact, 1e-12 * psi_intact);
    } else {
      EXPECT_EQ(e.st[0].status, JointStatus::Broken) << "G = " << G;
      EXPECT_EQ(e.st[0].mode, FailureMode::Shear);  // slip is the larger gap at point 0
      const double psi_broken = wa * joint_point_law(q, dn, dt2, 1.0, 0.0).psi;
      EXPECT_NEAR(e.ev.dissipated, psi_intact - psi_broken, 1e-12 * psi_intact);
      EXPECT_NEAR(e.ev.elastic_energy + e.ev.dissipated, psi_intact, 1e-12 * psi_intact);
    }
  }
}

// The pre-check says "below" only when every point is intact and under margin x strength.
TEST(JointElement, BelowStrengthIsConservative) {
  const JointProps p = test::macro_props();
  const JointRig rig;
  const double dn_peak = p.tensile_strength * kH / p.normal_penalty;
  const double dt_peak = p.cohesion * kH / p.tangential_penalty;
  auto below = [&](const Vec3& gap, const JointPointState* st, double margin) {
    return joint_below_strength(rig.positions(gap).data(), kH, p, st, margin);
  };
  EXPECT_TRUE(below({0, 0, 0}, kIntact3, 0.9));
  EXPECT_TRUE(below({0, 0, 0.8 * dn_peak}, kIntact3, 0.9));
  EXPECT_FALSE(below({0, 0, 0.95 * dn_peak}, kIntact3, 0.9));
  EXPECT_TRUE(below({0.8 * dt_peak, 0, 0}, kIntact3, 0.9));
  EXPECT_FALSE(below({0.95 * dt_peak, 0, 0}, kIntact3, 0.9));
  // Compression raises the shear strength (c - sigma_n tan phi) and never damages.
  EXPECT_TRUE(below({1.2 * dt_peak, 0, -10 * dn_peak}, kIntact3, 0.9));
  EXPECT_TRUE(below({0, 0, -100 * dn_peak}, kIntact3, 0.9));
  // Tension lowers it.
  EXPECT_FALSE(below({0.8 * dt_peak, 0, 0.5 * dn_peak}, kIntact3, 0.9));
  const JointPointState damaged[kJointPoints] = {
      kIntactJointPoint, {1e-6, 22e6, JointStatus::Softening, FailureMode::Shear},
      kIntactJointPoint};
  EXPECT_FALSE(below({0, 0, 0}, damaged, 0.9));
  // Whenever it says "below", a full evaluation indeed leaves every point intact.
  for (double s : {0.1, 0.5, 0.89}) {
    const Vec3 gap = {0.6 * s * dt_peak, 0.3 * s * dt_peak, s * dn_peak};
    if (!below(gap, kIntact3, 1.0)) continue;
    const Eval e = evaluate(rig.positions(gap), kH, p, kIntact3);
    for (const auto& st : e.st) EXPECT_EQ(st.status, JointStatus::Intact);
  }
}

TEST(JointElement, ValidatesMaterials) {
  // Sidobre rows (PHYSICS.md section 4): Macro, Feldspar, Quartz-Feldspar microcrack.
  EXPECT_NO_THROW(validate_joint_props(test::macro_props(), "case.yaml:3:1: fdem.joints.macro"));
  EXPECT_NO_THROW(validate_joint_props(test::feldspar_props(), "feldspar"));
  EXPECT_NO_THROW(validate_joint_props({0.1245e6, 0.775e6, 0.343, 0.0305, 0.183, 4e11, 4e11},
                                       "quartz-feldspar microcrack"));
  JointProps bad = test::macro_props();
  bad.g_ic = -1.0;
  try {
    validate_joint_props(bad, "case.yaml:7:3: fdem.joints.macro");
    ADD_FAILURE() << "negative G_IC accepted";
  } catch (const jetgroove::common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("case.yaml:7:3: fdem.joints.macro"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("g_ic"), std::string::npos);
  }
  bad = test::macro_props();
  bad.cohesion = 0.9 * bad.tensile_strength * bad.tan_phi;  // MC strength < 0 at the cut-off
  EXPECT_THROW(validate_joint_props(bad, "x"), jetgroove::common::ConfigError);
  bad = test::macro_props();
  bad.normal_penalty = 0.0;
  EXPECT_THROW(validate_joint_props(bad, "x"), jetgroove::common::ConfigError);
}
