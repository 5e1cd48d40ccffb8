// Acceptance tests of the joint law on a single 6-node joint (issue 5, point 4): peak tractions
// against T and c - sigma_n tan(phi), dissipated energy against G_IC / G_IIC, irreversibility,
// mixed mode between the pure modes, and the documented brittle (snap-back) limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "fdem/joints/joint_element.hpp"
#include "tests/fdem_joints/joint_rig.hpp"

using namespace jetgroove::fdem;
using jetgroove::fdem::test::JointDriver;
using jetgroove::fdem::test::Vec3;

namespace {

// Acceptance tolerance of issue 5 point 4. The discretisation error of the drivers below is far
// smaller: the traction is piecewise linear in the displacement, so the trapezoidal work is
// exact except on the two steps holding the kinks (peak, zero), i.e. < 1e-3 relative at
// kSteps; the sampled peak misses the true one by at most one step of elastic loading.
constexpr double kTol = 0.01;
constexpr int kSteps = 3000;

// Characteristic length used with a material: half the critical length at -20 MPa, so that
// every pure-mode test below has a positive softening length (see joint_critical_length).
double test_h(const JointProps& p) { return 0.5 * joint_critical_length(p, -20e6); }

struct PureModeResult {
  double peak;       // [Pa]
  double g;          // dissipated per area, from the work of the nodal forces [J/m2]
  double g_kernel;   // dissipated per area, sum of JointEval::dissipated [J/m2]
  bool broken;
  FailureMode mode;
};

PureModeResult mode_one(const JointProps& p, double h) {
  JointDriver d(p, h);
  const double dn_crit = 2.0 * p.g_ic / p.tensile_strength;
  double peak = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    d.go_to_gap({0, 0, 1.2 * dn_crit * i / kSteps});
    peak = std::max(peak, d.normal_traction());
  }
  return {peak, d.dissipated_per_area(), d.kernel_dissipated / d.rig.area(), d.broken(),
          d.st[0].mode};
}

// Mode II at a fixed normal stress sigma_n [Pa] <= 0: compression does not depend on damage,
// so a fixed normal gap holds sigma_n exactly throughout.
PureModeResult mode_two(const JointProps& p, double h, double sigma_n) {
  JointDriver d(p, h);
  const double dn = sigma_n * h / p.normal_penalty;
  for (int i = 1; i <= 50; ++i) d.go_to_gap({0, 0, dn * i / 50});
  const double stored_before = d.ev.elastic_energy;
  const double fs = p.cohesion - sigma_n * p.tan_phi;
  // Past zero traction (or past the peak when brittle).
  const double dt_end = 1.2 * std::max(2.0 * p.g_iic / fs, fs * h / p.tangential_penalty);
  double peak = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    d.go_to_gap({dt_end * i / kSteps, 0, dn});
    peak = std::max(peak, d.shear_traction());
    // Round-off: gaps ~1e-8 m are differences of coordinates ~0.2 m (2e-9 relative).
    EXPECT_NEAR(d.normal_traction(), sigma_n, 1e-7 * fs);
  }
  // The compressive energy stays stored (and equal to its value before the slip).
  EXPECT_NEAR(d.ev.elastic_energy, stored_before, 1e-9 * p.g_iic * d.rig.area());
  return {peak, d.dissipated_per_area(), d.kernel_dissipated / d.rig.area(), d.broken(),
          d.st[0].mode};
}

void expect_mode_one(const JointProps& p, const char* name) {
  const PureModeResult r = mode_one(p, test_h(p));
  std::printf("%s mode I: peak %.6g Pa (T %.6g, rel. err %.1e), G %.6g N/m (G_IC %.6g, rel. err "
              "%.1e; kernel-reported %.1e)\n",
              name, r.peak, p.tensile_strength, r.peak / p.tensile_strength - 1, r.g, p.g_ic,
              r.g / p.g_ic - 1, r.g_kernel / p.g_ic - 1);
  EXPECT_NEAR(r.peak, p.tensile_strength, kTol * p.tensile_strength);
  EXPECT_LE(r.peak, p.tensile_strength * (1 + 1e-12));  // never above the strength
  EXPECT_NEAR(r.g, p.g_ic, kTol * p.g_ic);
  EXPECT_NEAR(r.g_kernel, p.g_ic, kTol * p.g_ic);
  EXPECT_TRUE(r.broken);
  EXPECT_EQ(r.mode, FailureMode::Tensile);
}

void expect_mode_two(const JointProps& p, const char* name, double sigma_n) {
  const PureModeResult r = mode_two(p, test_h(p), sigma_n);
  const double fs = p.cohesion - sigma_n * p.tan_phi;
  std::printf("%s mode II at sigma_n %.3g Pa: peak %.6g Pa (c - sigma_n tan phi %.6g, rel. err "
              "%.1e), G %.6g N/m (G_IIC %.6g, rel. err %.1e; kernel-reported %.1e)\n",
              name, sigma_n, r.peak, fs, r.peak / fs - 1, r.g, p.g_iic, r.g / p.g_iic - 1,
              r.g_kernel / p.g_iic - 1);
  EXPECT_NEAR(r.peak, fs, kTol * fs);
  EXPECT_LE(r.peak, fs * (1 + 1e-12));
  EXPECT_NEAR(r.g, p.g_iic, kTol * p.g_iic);
  EXPECT_NEAR(r.g_kernel, p.g_iic, kTol * p.g_iic);
  EXPECT_TRUE(r.broken);
  EXPECT_EQ(r.mode, FailureMode::Shear);
}

}  // namespace

TEST(JointLaw, ModeOnePeakAndEnergyMacro) { expect_mode_one(test::macro_props(), "Macro"); }
TEST(JointLaw, ModeOnePeakAndEnergyFeldspar) {
  expect_mode_one(test::feldspar_props(), "Feldspar");
}

TEST(JointLaw, ModeTwoPeakAndEnergyMacro) {
  for (double sn : {0.0, -5e6, -20e6}) expect_mode_two(test::macro_props(), "Macro", sn);
}
TEST(JointLaw, ModeTwoPeakAndEnergyFeldspar) {
  for (double sn : {0.0, -5e6, -20e6}) expect_mode_two(test::feldspar_props(), "Feldspar", sn);
}

namespace {

// Normal gap that holds the normal traction at sigma_n [Pa] > 0 at slip dt (secant iteration
// on a copy of the state; tension relaxes with damage, so the gap has to grow).
double gap_for_tension(const JointDriver& d, double dt, double sigma_n, double dn) {
  for (int it = 0; it < 200; ++it) {
    JointPointState st[kJointPoints] = {d.st[0], d.st[1], d.st[2]};
    const auto x = d.rig.positions(Vec3{dt, 0, dn});
    double f[18];
    joint_forces(x.data(), d.h, d.props, st, f, nullptr);
    double fn = 0.0;
    const Vec3 n = d.rig.normal();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) fn -= f[9 + 3 * i + k] * n[k];
    const double sn = fn / d.rig.area();
    if (std::abs(sn - sigma_n) < 1e-13 * sigma_n) break;
    dn *= sigma_n / sn;
  }
  return dn;
}

}  // namespace

// Mode II under a small tension held constant: the shear peak is the Mohr-Coulomb strength at
// that tension. (Its dissipation is not G_IIC: as the shear softens, the damage also lowers
// the tensile capacity, the gap must open to hold the tension, and the path turns mixed.)
TEST(JointLaw, ModeTwoPeakUnderSmallTension) {
  for (const JointProps& p : {test::macro_props(), test::feldspar_props()}) {
    const double sigma_n = 0.2 * p.tensile_strength;
    const double fs = p.cohesion - sigma_n * p.tan_phi;
    JointDriver d(p, test_h(p));
    const double dt_peak = fs * d.h / p.tangential_penalty;
    double dn = sigma_n * d.h / p.normal_penalty, peak = 0.0;
    for (int i = 1; i <= kSteps; ++i) {
      const double dt = 1.5 * dt_peak * i / kSteps;
      dn = gap_for_tension(d, dt, sigma_n, dn);
      d.go_to_gap({dt, 0, dn});
      // Round-off: gaps ~1e-8 m are differences of coordinates ~0.2 m (2e-9 relative).
      EXPECT_NEAR(d.normal_traction(), sigma_n, 1e-7 * fs);
      peak = std::max(peak, d.shear_traction());
    }
    std::printf("tension %.4g Pa: shear peak %.6g Pa, c - sigma_n tan phi %.6g Pa, rel. err "
                "%.1e\n", sigma_n, peak, fs, peak / fs - 1);
    EXPECT_NEAR(peak, fs, kTol * fs);
    EXPECT_LE(peak, fs * (1 + 1e-12));
    EXPECT_EQ(d.st[0].status, JointStatus::Softening);
  }
}

// Unload-reload in mode I: unloading is linear to the origin with the damaged (secant)
// stiffness and dissipates nothing; the dissipation at the unloading point is G_IC D (the
// property of linear softening with secant unloading); reloading rejoins the envelope and the
// total to failure is still G_IC.
TEST(JointLaw, IrreversibleUnloadReload) {
  const JointProps p = test::macro_props();
  JointDriver d(p, test_h(p));
  const double dn_crit = 2.0 * p.g_ic / p.tensile_strength;
  const double dn_peak = p.tensile_strength * d.h / p.normal_penalty;
  const double dn_mid = 0.5 * (dn_peak + dn_crit);
  for (int i = 1; i <= kSteps; ++i) d.go_to_gap({0, 0, dn_mid * i / kSteps});
  const double dmg = d.st[0].damage;
  EXPECT_NEAR(dmg, 0.5, 1e-7);  // halfway along the softening branch (round-off as above)
  EXPECT_EQ(d.st[0].status, JointStatus::Softening);
  EXPECT_NEAR(d.dissipated_per_area(), p.g_ic * dmg, kTol * p.g_ic * dmg);
  const double secant = d.normal_traction() / dn_mid;
  const double g_at_unload = d.dissipated_per_area();
  const double kernel_at_unload = d.kernel_dissipated;
  for (int i = kSteps - 1; i >= 0; --i) {  // unload to closed, then 10 % into compression
    const double dn = dn_mid * i / kSteps;
    d.go_to_gap({0, 0, dn});
    if (dn > 0) {
      EXPECT_NEAR(d.normal_traction(), secant * dn, 1e-9 * p.tensile_strength);
    }
  }
  d.go_to_gap({0, 0, -0.1 * dn_peak});
  // Compression keeps the full penalty whatever the damage.
  EXPECT_NEAR(d.normal_traction(), -0.1 * p.tensile_strength, 1e-9 * p.tensile_strength);
  EXPECT_NEAR(d.st[0].damage, dmg, 1e-12);
  EXPECT_NEAR(d.kernel_dissipated, kernel_at_unload, 1e-9 * kernel_at_unload);  // round-off
  d.go_to_gap({0, 0, 0});
  EXPECT_NEAR(d.dissipated_per_area(), g_at_unload, 1e-6 * g_at_unload);
  // Reload along the secant, then on to failure.
  double peak_reload = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    d.go_to_gap({0, 0, 1.2 * dn_crit * i / kSteps});
    peak_reload = std::max(peak_reload, d.normal_traction());
  }
  EXPECT_NEAR(peak_reload, p.tensile_strength * (1 - dmg), kTol * p.tensile_strength);
  EXPECT_TRUE(d.broken());
  EXPECT_NEAR(d.dissipated_per_area(), p.g_ic, kTol * p.g_ic);
}

// A broken joint carries no tension and no shear, and still resists interpenetration with the
// intact normal penalty (the same stiffness as before failure: no jump at the hand-over).
TEST(JointLaw, BrokenJointOnlyResistsCompression) {
  const JointProps p = test::macro_props();
  JointDriver d(p, test_h(p));
  const double dn_crit = 2.0 * p.g_ic / p.tensile_strength;
  for (int i = 1; i <= kSteps; ++i) d.go_to_gap({0, 0, 1.01 * dn_crit * i / kSteps});
  ASSERT_TRUE(d.broken());
  const double dn_peak = p.tensile_strength * d.h / p.normal_penalty;
  d.go_to_gap({3 * dn_peak, 2 * dn_peak, 5 * dn_peak});
  EXPECT_EQ(d.normal_traction(), 0.0);
  EXPECT_EQ(d.shear_traction(), 0.0);  // exactly: the secant stiffnesses are 0 at D = 1
  d.go_to_gap({3 * dn_peak, -2 * dn_peak, -0.5 * dn_peak});
  EXPECT_NEAR(d.normal_traction(), -0.5 * p.tensile_strength, 1e-9 * p.tensile_strength);
  EXPECT_LT(d.shear_traction(), 1e-12 * p.tensile_strength);  // round-off of the frame only
  EXPECT_EQ(d.st[0].mode, FailureMode::Tensile);
}

namespace {

struct MixedResult {
  double g;             // dissipated per area to failure [J/m2]
  double g_kernel;      // the same, as reported by the kernel [J/m2]
  double max_excess;    // max over the path of the traction beyond the strength surface [-]
  FailureMode mode;
};

// Proportional path at angle theta [rad] in the plane of the normalised gaps (opening /
// dn_crit, slip / dt_crit at sigma_n = 0), driven until the joint is broken.
MixedResult mixed_path(const JointProps& p, double theta) {
  JointDriver d(p, test_h(p));
  const double dn_crit = 2.0 * p.g_ic / p.tensile_strength;
  const double dt_crit = 2.0 * p.g_iic / p.cohesion;
  double excess = 0.0;
  for (int i = 1; i <= kSteps && !d.broken(); ++i) {
    const double lam = 3.0 * i / kSteps;  // far enough to break on every path
    d.go_to_gap({lam * std::sin(theta) * dt_crit, 0, lam * std::cos(theta) * dn_crit});
    const double sn = d.normal_traction();
    const double fs = p.cohesion - std::min(sn, p.tensile_strength) * p.tan_phi;
    excess = std::max({excess, sn / p.tensile_strength - 1, d.shear_traction() / fs - 1});
  }
  EXPECT_TRUE(d.broken()) << "theta " << theta;
  return {d.dissipated_per_area(), d.kernel_dissipated / d.rig.area(), excess, d.st[0].mode};
}

}  // namespace

// Mixed mode: the fracture energy moves from G_IC to G_IIC as the path turns from opening to
// slip, never leaving the interval between them, and the tractions stay inside the
// Mohr-Coulomb / tension cut-off surface along the whole path.
TEST(JointLaw, MixedModeBetweenPureModes) {
  for (const JointProps& p : {test::macro_props(), test::feldspar_props()}) {
    const double pi = std::acos(-1.0);
    std::vector<double> g;
    for (int a = 0; a <= 12; ++a) {
      const MixedResult r = mixed_path(p, a * pi / 24);
      std::printf("theta %5.1f deg: G %.6g N/m (kernel-reported %.6g), strength excess %.3g, "
                  "mode %d\n",
                  a * 7.5, r.g, r.g_kernel, r.max_excess, static_cast<int>(r.mode));
      g.push_back(r.g);
      EXPECT_LT(r.max_excess, kTol);
      EXPECT_NEAR(r.g_kernel, r.g, kTol * r.g);  // what the energy audit will be told
    }
    EXPECT_NEAR(g.front(), p.g_ic, kTol * p.g_ic);
    EXPECT_NEAR(g.back(), p.g_iic, kTol * p.g_iic);
    // Monotonic and inside [G_IC, G_IIC] up to the elastic energy of the other mode, which is
    // released at failure on top of the fracture energy (< 0.2 % of G_IIC here); the 1 %
    // acceptance tolerance of G_IIC bounds it.
    const double slack = kTol * p.g_iic;
    for (size_t i = 1; i < g.size(); ++i) {
      EXPECT_GE(g[i], g[i - 1] - slack) << "not monotonic at step " << i;
      EXPECT_GE(g[i], p.g_ic - slack);
      EXPECT_LE(g[i], p.g_iic + slack);
    }
  }
}

// Beyond joint_critical_length the penalty is too soft for the fracture energy (the peak
// elastic energy T^2 h / (2 p_n) alone exceeds G_IC): the law turns brittle, drops to zero
// right after the peak and dissipates that elastic energy (documented limit, not G_IC).
TEST(JointLaw, BrittleBeyondCriticalLength) {
  const JointProps p = test::macro_props();
  const double h_open = 2.0 * p.g_ic * p.normal_penalty / (p.tensile_strength * p.tensile_strength);
  EXPECT_NEAR(joint_critical_length(p, 0.0),
              std::min(h_open, 2.0 * p.g_iic * p.tangential_penalty / (p.cohesion * p.cohesion)),
              1e-12 * h_open);
  const double h = 2.0 * h_open;
  JointDriver d(p, h);
  const double dn_peak = p.tensile_strength * h / p.normal_penalty;
  double peak = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    d.go_to_gap({0, 0, 1.5 * dn_peak * i / kSteps});
    peak = std::max(peak, d.normal_traction());
  }
  const double expected = 0.5 * p.tensile_strength * dn_peak;
  std::printf("brittle: G %.6g N/m, peak elastic energy %.6g N/m, G_IC %.6g N/m\n",
              d.dissipated_per_area(), expected, p.g_ic);
  EXPECT_TRUE(d.broken());
  EXPECT_NEAR(peak, p.tensile_strength, kTol * p.tensile_strength);
  EXPECT_NEAR(d.dissipated_per_area(), expected, kTol * expected);
  EXPECT_NEAR(d.kernel_dissipated / d.rig.area(), expected, 1e-9 * expected);
  // Slip under 20 MPa compression: the limit shrinks with f_s = c + 20 MPa tan(phi).
  const double fs = p.cohesion + 20e6 * p.tan_phi;
  const double h_slip = 2.0 * p.g_iic * p.tangential_penalty / (fs * fs);
  EXPECT_NEAR(joint_critical_length(p, -20e6), h_slip, 1e-12 * h_slip);
  const PureModeResult r = mode_two(p, 2.0 * h_slip, -20e6);
  const double expected_slip = fs * fs * 2.0 * h_slip / (2.0 * p.tangential_penalty);
  std::printf("brittle slip: G %.6g N/m, peak elastic energy %.6g N/m, G_IIC %.6g N/m\n", r.g,
              expected_slip, p.g_iic);
  EXPECT_TRUE(r.broken);
  EXPECT_NEAR(r.g, expected_slip, kTol * expected_slip);
}

// The dissipation the kernel reports (for the energy audit) does not depend on the step size
// in pure modes: a 4-step mode I and a 3-step mode II still report G exactly (round-off only),
// while the trapezoidal work of such coarse steps would not resolve the curve.
TEST(JointLaw, ReportedDissipationIndependentOfStepSize) {
  for (const JointProps& p : {test::macro_props(), test::feldspar_props()}) {
    const double h = test_h(p);
    JointDriver one(p, h);
    const double dn_crit = 2.0 * p.g_ic / p.tensile_strength;
    for (double s : {0.3, 0.7, 0.9, 1.3}) one.go_to_gap({0, 0, s * dn_crit});
    EXPECT_TRUE(one.broken());
    EXPECT_NEAR(one.kernel_dissipated / one.rig.area(), p.g_ic, 1e-9 * p.g_ic);
    JointDriver two(p, h);
    const double dn = -5e6 * h / p.normal_penalty;
    const double dt_crit = 2.0 * p.g_iic / (p.cohesion + 5e6 * p.tan_phi);
    for (double s : {0.6, 0.8, 1.1}) two.go_to_gap({0, s * dt_crit, dn});
    EXPECT_TRUE(two.broken());
    EXPECT_NEAR(two.kernel_dissipated / two.rig.area(), p.g_iic, 1e-9 * p.g_iic);
  }
}

// Energy bookkeeping on a non-proportional path (opening, slip, unloading, compression with
// slip, re-opening to failure): the work done on the joint equals the energy it stores plus the
// dissipation it reports, so the solver's energy audit can rely on JointEval. The tolerance is
// the 1 % the audit itself allows (measured gap: the trapezoidal rule at kSteps per leg).
TEST(JointLaw, WorkEqualsStoredPlusReportedDissipation) {
  for (const JointProps& p : {test::macro_props(), test::feldspar_props()}) {
    JointDriver d(p, test_h(p));
    const double dn_peak = p.tensile_strength * d.h / p.normal_penalty;
    const double dt_peak = p.cohesion * d.h / p.tangential_penalty;
    const double dn_crit = 2.0 * p.g_ic / p.tensile_strength;
    const Vec3 legs[] = {{0.5 * dt_peak, 0, 1.05 * dn_peak},
                         {1.1 * dt_peak, 0.3 * dt_peak, 1.1 * dn_peak},
                         {0.2 * dt_peak, 0.1 * dt_peak, 0.2 * dn_peak},
                         {1.2 * dt_peak, -0.4 * dt_peak, -3 * dn_peak},
                         {0.3 * dt_peak, 0.2 * dt_peak, 0.5 * dn_peak},
                         {2.0 * dt_peak, 0.5 * dt_peak, 1.5 * dn_crit}};
    Vec3 from{0, 0, 0};
    for (const Vec3& to : legs) {
      for (int i = 1; i <= kSteps; ++i) {
        const double a = static_cast<double>(i) / kSteps;
        d.go_to_gap({from[0] + a * (to[0] - from[0]), from[1] + a * (to[1] - from[1]),
                     from[2] + a * (to[2] - from[2])});
      }
      from = to;
      const double balance = d.work - d.ev.elastic_energy - d.kernel_dissipated;
      EXPECT_LE(std::abs(balance), kTol * d.kernel_dissipated + 1e-12 * d.work)
          << "after leg ending at opening " << to[2];
    }
    std::printf("path: work %.6g J, stored %.3g J, reported dissipation %.6g J, broken %d\n",
                d.work, d.ev.elastic_energy, d.kernel_dissipated, d.broken());
    EXPECT_TRUE(d.broken());
  }
}
