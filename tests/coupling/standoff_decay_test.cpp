// Standoff decay and width law: recovery of known x_c, n from synthetic series, the
// single-standoff defaults, and the force-conserving width beyond the fitted range.
#include "coupling/standoff_decay.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "coupling/jet_model.hpp"
#include "coupling/table/jet_load.hpp"

namespace jetgroove::coupling {
namespace {

std::vector<double> series(const DecayFit& law, const std::vector<double>& s) {
  std::vector<double> p;
  for (double v : s) p.push_back(law.p0(v));
  return p;
}

DecayFit law(double p_core, double x_c, double n) {
  DecayFit d;
  d.p_core = p_core;
  d.x_c = x_c;
  d.n = n;
  return d;
}

// Exact data: the log-space residual is zero at the truth; the x_c search stops at 1e-13
// relative, so the 1 % criterion of the issue is met by orders of magnitude (1e-6 asserted).
TEST(StandoffDecay, RecoversKnownCoreLengthAndExponent) {
  const std::vector<double> s = {2e-3, 3e-3, 4e-3, 5e-3, 7e-3, 10e-3, 14e-3, 20e-3};
  for (const DecayFit& t : {law(207e6, 6.2e-3, 2.0), law(190e6, 4.5e-3, 1.6), law(2e8, 8e-3, 2.4)}) {
    const DecayFit f = fit_decay(s, series(t, s), 6.2e-3, 2.0);
    EXPECT_TRUE(f.x_c_fitted);
    EXPECT_TRUE(f.n_fitted);
    EXPECT_NEAR(f.x_c / t.x_c, 1.0, 1e-6);
    EXPECT_NEAR(f.n / t.n, 1.0, 1e-6);
    EXPECT_NEAR(f.p_core / t.p_core, 1.0, 1e-6);
    EXPECT_TRUE(f.note.empty());
  }
}

TEST(StandoffDecay, SingleStandoffUsesDocumentedDefaults) {
  const DecayFit in_core = fit_decay({3e-3}, {207e6}, 6.2e-3, 2.0);
  EXPECT_FALSE(in_core.x_c_fitted);
  EXPECT_FALSE(in_core.n_fitted);
  EXPECT_EQ(in_core.x_c, 6.2e-3);
  EXPECT_EQ(in_core.n, 2.0);
  EXPECT_NEAR(in_core.p_core, 207e6, 1e-12 * 207e6);  // through ln and exp: rounding only
  EXPECT_NE(in_core.note.find("single standoff"), std::string::npos);
  // Beyond the default core the one peak is scaled back: p_core = p0 (s / x_c)^n.
  const DecayFit far = fit_decay({12.4e-3}, {50e6}, 6.2e-3, 2.0);
  EXPECT_NEAR(far.p_core, 200e6, 1e-12 * 200e6);
  EXPECT_NEAR(far.p0(12.4e-3), 50e6, 1e-12 * 50e6);
}

TEST(StandoffDecay, StandoffsInsideTheCoreHoldTheExponent) {
  // The benchmark situation: 3 and 4 mm are both inside a 6.2 mm core.
  const DecayFit f = fit_decay({3e-3, 4e-3}, {207e6, 205e6}, 6.2e-3, 2.0);
  EXPECT_FALSE(f.n_fitted);
  EXPECT_FALSE(f.x_c_fitted);
  EXPECT_EQ(f.n, 2.0);
  EXPECT_NEAR(f.p_core, std::sqrt(207e6 * 205e6), 1e-6 * 207e6);  // least squares in ln p0
  EXPECT_FALSE(f.note.empty());
}

TEST(StandoffDecay, StandoffsBeyondTheCoreFitTheExponent) {
  const std::vector<double> s = {8e-3, 10e-3, 15e-3, 20e-3};
  const DecayFit t = law(2e8, 5e-3, 1.8);
  const DecayFit f = fit_decay(s, series(t, s), 6.2e-3, 2.0);
  EXPECT_FALSE(f.x_c_fitted);  // p_core and x_c are not separable without a core point
  EXPECT_TRUE(f.n_fitted);
  EXPECT_NEAR(f.n, 1.8, 1e-9);
  for (double v : s) EXPECT_NEAR(f.p0(v) / t.p0(v), 1.0, 1e-9);
}

TEST(StandoffDecay, RejectsUnsortedOrNonPositiveSeries) {
  EXPECT_THROW(fit_decay({3e-3, 2e-3}, {2e8, 2e8}, 6.2e-3, 2.0), common::NumericsError);
  EXPECT_THROW(fit_decay({3e-3}, {-1.0}, 6.2e-3, 2.0), common::NumericsError);
  EXPECT_THROW(fit_decay({}, {}, 6.2e-3, 2.0), common::NumericsError);
}

TEST(WidthLaw, RecoversCoreWidthAndGrowthExponent) {
  const DecayFit d = law(2e8, 6.2e-3, 2.2);
  const std::vector<double> s = {2e-3, 3e-3, 4e-3, 6e-3, 8e-3, 10e-3, 12e-3};
  std::vector<double> w;
  for (double v : s) w.push_back(0.6e-3 * std::pow(std::max(1.0, v / 6.2e-3), 1.13));
  const WidthLaw f = fit_width_law(s, w, d);
  EXPECT_TRUE(f.w_fitted);
  EXPECT_TRUE(f.m_fitted);
  EXPECT_NEAR(f.w_core / 0.6e-3, 1.0, 1e-12);  // linear least squares on exact data
  EXPECT_NEAR(f.m, 1.13, 1e-12);
  EXPECT_NEAR(f.width(15e-3) / (0.6e-3 * std::pow(15.0 / 6.2, 1.13)), 1.0, 1e-12);
}

TEST(WidthLaw, WithoutFarStandoffsGrowthKeepsTheForce) {
  // Benchmark situation: 3 and 4 mm inside the core. w_core is the geometric mean (least
  // squares in ln w); m = n / 2, so p0 w^2 is the same at every standoff beyond the core.
  const DecayFit d = law(2e8, 6.2e-3, 2.0);
  const WidthLaw f = fit_width_law({3e-3, 4e-3}, {0.60e-3, 0.62e-3}, d);
  EXPECT_TRUE(f.w_fitted);
  EXPECT_FALSE(f.m_fitted);
  EXPECT_EQ(f.m, 1.0);
  EXPECT_NEAR(f.w_core, std::sqrt(0.60e-3 * 0.62e-3), 1e-15);
  const double core_force = d.p0(3e-3) * f.w_core * f.w_core;
  for (double s : {8e-3, 12e-3, 30e-3})
    EXPECT_NEAR(d.p0(s) * std::pow(f.width(s), 2) / core_force, 1.0, 1e-12) << s;
}

TEST(WidthLaw, SingleStandoffIsHeldInTheCore) {
  const DecayFit d = law(2e8, 6.2e-3, 2.0);
  const WidthLaw one = fit_width_law({3e-3}, {0.7e-3}, d);
  EXPECT_FALSE(one.w_fitted);
  EXPECT_NEAR(one.width(5e-3), 0.7e-3, 1e-15);
  EXPECT_NEAR(one.width(12.4e-3), 1.4e-3, 1e-15);  // (12.4 / 6.2)^(n/2) = 2
  EXPECT_THROW(fit_width_law({3e-3}, {0.0}, d), common::NumericsError);
}

TEST(JetModel, TableRowsFollowTheModelAndKeepTheForce) {
  ShapeFit a, b;
  a.shape = b.shape = "gaussian";
  a.kind = b.kind = ShapeKind::Gaussian;
  a.p0 = 207e6, a.width = 0.60e-3;
  b.p0 = 205e6, b.width = 0.62e-3;
  const JetModel m = build_jet_model({3e-3, 4e-3}, {a, b}, 6.2e-3, 2.0);
  TableGrid g;
  const BoundaryTable t = build_table(m, g, 3e-3, 20e6);
  EXPECT_EQ(t.s.front(), 3e-3);
  EXPECT_DOUBLE_EQ(t.s.back(), 33e-3);
  EXPECT_EQ(t.tail_exponent, 2.0);
  EXPECT_TRUE(t.fit.decay_defaults);
  const JetLoad load = JetLoad::from_table(t);
  EXPECT_DOUBLE_EQ(load.increment(0.0, 3e-3), m.decay.p0(3e-3));
  // Far beyond the core the force p0 pi w^2 / ln2 equals the one at the end of the data.
  const double f4 = M_PI * m.decay.p0(4e-3) * std::pow(m.width.width(4e-3), 2) / std::log(2.0);
  const ShapeFit at20 = m.at(20e-3);
  EXPECT_NEAR(at20.force() / f4, 1.0, 1e-12);
  // Table node value = model value at a node.
  EXPECT_DOUBLE_EQ(load.increment(t.r[17], t.s[40]), m.increment(t.r[17], t.s[40]));
}

}  // namespace
}  // namespace jetgroove::coupling
