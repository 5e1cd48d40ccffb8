// Profile fits: recovery of known quadratic / Gaussian / super-Gaussian shapes (exact and with
// 5 % noise), the force-matched quadratic, quality metrics and the shape registry.
#include "coupling/profile_shape.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/error.hpp"

namespace jetgroove::coupling {
namespace {

using ::testing::HasSubstr;

IncrementProfile synthetic(const ShapeFit& truth, double r_max, int n, double noise = 0.0,
                           unsigned seed = 1) {
  IncrementProfile p;
  p.standoff = 3e-3;
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise * truth.p0);
  for (int i = 0; i < n; ++i) {
    const double r = r_max * i / (n - 1);
    p.r.push_back(r);
    p.dp.push_back(truth.value(r) + (noise > 0 ? gauss(rng) : 0.0));
  }
  return p;
}

ShapeFit truth(ShapeKind kind, double p0, double width, double k = 2) {
  ShapeFit t;
  t.kind = kind;
  t.p0 = p0;
  t.width = width;
  t.exponent = k;
  return t;
}

double rel(double a, double b) { return std::abs(a / b - 1.0); }

// Exact data: the fits minimise a residual that is exactly zero at the truth, so only the
// optimiser's stopping tolerance (1e-14 in width) and rounding remain; 1e-6 is the criterion.
TEST(ProfileFit, RecoversExactQuadratic) {
  const ShapeFit t = truth(ShapeKind::Quadratic, 210e6, 0.85e-3);
  const ShapeFit f = fit_profile("quadratic", synthetic(t, 3e-3, 301));
  EXPECT_LT(rel(f.p0, t.p0), 1e-6);
  EXPECT_LT(rel(f.width, t.width), 1e-6);
}

TEST(ProfileFit, RecoversExactGaussian) {
  const ShapeFit t = truth(ShapeKind::Gaussian, 205e6, 0.6e-3);
  const ShapeFit f = fit_profile("gaussian", synthetic(t, 3e-3, 301));
  EXPECT_LT(rel(f.p0, t.p0), 1e-6);
  EXPECT_LT(rel(f.width, t.width), 1e-6);
}

TEST(ProfileFit, RecoversExactSuperGaussian) {
  for (double k : {1.5, 3.0, 4.5}) {
    const ShapeFit t = truth(ShapeKind::SuperGaussian, 190e6, 0.7e-3, k);
    const ShapeFit f = fit_profile("super_gaussian", synthetic(t, 3e-3, 301));
    EXPECT_LT(rel(f.p0, t.p0), 1e-6) << k;
    EXPECT_LT(rel(f.width, t.width), 1e-6) << k;
    EXPECT_LT(rel(f.exponent, k), 1e-6) << k;
  }
}

// Force-matched quadratic on exact quadratic data: p0 from the even polynomial is exact; a
// carries the trapezoid error of the force, (h/a)^2 / 2 = 1.7e-7 for h = 0.5 um, a = 0.85 mm.
TEST(ProfileFit, ForceMatchedQuadraticRecoversExactQuadratic) {
  const ShapeFit t = truth(ShapeKind::Quadratic, 210e6, 0.85e-3);
  const IncrementProfile p = synthetic(t, 2e-3, 4001);
  const ShapeFit f = fit_profile("quadratic_force", p);
  EXPECT_LT(rel(f.p0, t.p0), 1e-6);
  EXPECT_LT(rel(f.width, t.width), 1e-6);
  EXPECT_LT(std::abs(assess_fit(f, p).force_error), 1e-12);  // force-matched by construction
}

// 5 % noise: sigma = 0.05 p0, independent per point. The scatter of a fitted parameter is
// set by the noise and the number of points (Cramer-Rao): for 1201 points over 3 mm it is
// 0.5 % in p0 and r_half (measured over 200 seeds: 0.48 % / 0.57 % for the Gaussian), so the
// 2 % criterion sits at 4 standard deviations for every seed.
TEST(ProfileFit, RecoversShapesWithFivePercentNoise) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const ShapeFit q = truth(ShapeKind::Quadratic, 210e6, 0.85e-3);
    const ShapeFit fq = fit_profile("quadratic", synthetic(q, 3e-3, 1201, 0.05, seed));
    EXPECT_LT(rel(fq.p0, q.p0), 0.02) << seed;
    EXPECT_LT(rel(fq.width, q.width), 0.02) << seed;
    // The force-matched quadratic takes p0 from the near-axis polynomial (tested) and a from
    // the force integral of the noisy data, whose r-weighted tail noise alone scatters F by
    // ~4 % here (a by ~2 %): a matches the data's force instead, tested exactly above.
    const ShapeFit fm = fit_profile("quadratic_force", synthetic(q, 3e-3, 1201, 0.05, seed));
    EXPECT_LT(rel(fm.p0, q.p0), 0.02) << seed;
    const ShapeFit g = truth(ShapeKind::Gaussian, 205e6, 0.6e-3);
    const ShapeFit fg = fit_profile("gaussian", synthetic(g, 3e-3, 1201, 0.05, seed));
    EXPECT_LT(rel(fg.p0, g.p0), 0.02) << seed;
    EXPECT_LT(rel(fg.width, g.width), 0.02) << seed;
    const ShapeFit s = truth(ShapeKind::SuperGaussian, 190e6, 0.7e-3, 3.0);
    const ShapeFit fs = fit_profile("super_gaussian", synthetic(s, 3e-3, 1201, 0.05, seed));
    EXPECT_LT(rel(fs.p0, s.p0), 0.02) << seed;
    EXPECT_LT(rel(fs.width, s.width), 0.02) << seed;
  }
}

// The super-Gaussian exponent is the least determined parameter: its Cramer-Rao scatter is
// 3.4 % at 301 points and 1.7 % at 1201 (scaling 1 / sqrt(N)); 16001 points bring it to
// 0.47 %, so the 2 % criterion again sits at 4 standard deviations.
TEST(ProfileFit, RecoversSuperGaussianExponentWithFivePercentNoise) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const ShapeFit s = truth(ShapeKind::SuperGaussian, 190e6, 0.7e-3, 3.0);
    const ShapeFit fs = fit_profile("super_gaussian", synthetic(s, 3e-3, 16001, 0.05, seed));
    EXPECT_LT(rel(fs.exponent, 3.0), 0.02) << seed;
    EXPECT_LT(rel(fs.p0, s.p0), 0.02) << seed;
    EXPECT_LT(rel(fs.width, s.width), 0.02) << seed;
  }
}

TEST(ProfileFit, AnalyticForcesMatchQuadrature) {
  // Independent reference: trapezoid on a fine grid, error ~ (h / width)^2 ~ 1e-7.
  for (const ShapeFit& t : {truth(ShapeKind::Quadratic, 2e8, 0.8e-3),
                            truth(ShapeKind::Gaussian, 2e8, 0.6e-3),
                            truth(ShapeKind::SuperGaussian, 2e8, 0.6e-3, 3.3)}) {
    const IncrementProfile p = synthetic(t, 5e-3, 20001);
    EXPECT_NEAR(trapezoid_force(p.r, p.dp) / t.force(), 1.0, 1e-6);
  }
}

TEST(ProfileFit, QualityOfAScaledShape) {
  // A fit 1 % above a quadratic (whose data peak and half radius the data measures give
  // exactly): peak and force errors are +1 %; the RMS is 1 % of the RMS of the unit
  // quadratic over r < 3 r_half (computed independently here; 3 r_half = 1.697 mm lies
  // between grid points, so the point count is unambiguous).
  const double a = 0.8e-3;
  const ShapeFit t = truth(ShapeKind::Quadratic, 2e8, a);
  const IncrementProfile p = synthetic(t, 4e-3, 2001);
  ShapeFit f = t;
  f.p0 *= 1.01;
  const FitQuality q = assess_fit(f, p);
  EXPECT_NEAR(q.peak_error, 0.01, 1e-12);
  EXPECT_NEAR(q.force_error, 0.01, 1e-5);  // trapezoid of the data: (h/a)^2 ~ 6e-6
  double sum = 0;
  int n = 0;
  for (double r : p.r)
    if (r < 3 * a / std::sqrt(2.0)) sum += std::pow(0.01 * std::max(0.0, 1 - r * r / (a * a)), 2), ++n;
  EXPECT_NEAR(q.rms, std::sqrt(sum / n), 1e-12);
}

TEST(ProfileFit, DataPeakAndHalfRadius) {
  // Quadratic data: the even polynomial near the axis is exact; the half crossing between
  // two points is linear interpolation of a quadratic, error <= h^2 / (8 a) ~ 1e-5 relative.
  const ShapeFit q = truth(ShapeKind::Quadratic, 2e8, 0.8e-3);
  const IncrementProfile pq = synthetic(q, 3e-3, 601);
  EXPECT_NEAR(data_peak(pq) / 2e8, 1.0, 1e-12);
  EXPECT_NEAR(data_half_radius(pq) / (0.8e-3 / std::sqrt(2.0)), 1.0, 1e-5);
  // Gaussian data: the (1, r^2, r^4) polynomial over r < 0.75 r_half leaves the r^6 term
  // ((ln2 x^2)^3 / 6 <= 5e-3 at the window edge), which biases p0 low by 1.9e-4; the half
  // radius follows from it by x = 1 + bias / (2 ln2) = 1.34e-4.
  const ShapeFit g = truth(ShapeKind::Gaussian, 2e8, 0.6e-3);
  const IncrementProfile pg = synthetic(g, 3e-3, 601);
  EXPECT_NEAR(data_peak(pg) / 2e8, 1.0, 2.5e-4);
  EXPECT_NEAR(data_half_radius(pg) / 0.6e-3, 1.0, 2e-4);
}

TEST(ProfileFit, UnknownShapeNameListsValidOnes) {
  const ShapeFit t = truth(ShapeKind::Gaussian, 2e8, 0.6e-3);
  try {
    fit_profile("gausian", synthetic(t, 3e-3, 101));
    FAIL() << "expected ConfigError";
  } catch (const common::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown profile shape \"gausian\" (valid: quadratic, "
                                    "quadratic_force, gaussian, super_gaussian)"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean \"gaussian\""));
  }
}

TEST(ProfileFit, ProfileWithoutHalfCrossingIsANumericsError) {
  const ShapeFit t = truth(ShapeKind::Gaussian, 2e8, 2e-3);
  EXPECT_THROW(fit_profile("gaussian", synthetic(t, 1e-3, 51)), common::NumericsError);
}

}  // namespace
}  // namespace jetgroove::coupling
