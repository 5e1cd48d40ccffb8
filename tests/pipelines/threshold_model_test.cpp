// Threshold model (PHYSICS.md section 5): static depth against the closed form, the rate-law
// fit against a series integrated independently (fine-step RK4 here), bad input, and the
// cross-check of a small run directory.
#include "pipelines/threshold_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/error.hpp"
#include "common/files.hpp"
#include "coupling/table/boundary_table.hpp"

namespace fs = std::filesystem;
using namespace jetgroove;
using pipelines::DepthSeries;
using pipelines::JetRise;
using pipelines::RateLaw;
using pipelines::ThresholdModel;

namespace {

// Message of the exception `f` throws as type E ("" if it throws nothing).
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

// dh/dt of the erosion law, written out again here (no cap: the fine step below is far inside
// RK4's stability limit dt k n / (S + h) < 2.8).
double reference_rate(const ThresholdModel& m, const JetRise& rise, const RateLaw& law, double t, double h) {
  double f = 1.0;
  const double u = (t - rise.t_start) / rise.t_ramp;
  if (u <= 0) f = 0.0;
  else if (u < 1) f = rise.smoothstep ? u * u * (3 - 2 * u) : u;
  const double p = m.p_core * std::min(1.0, std::pow(m.x_c / (m.standoff + h), m.n));
  return law.k * std::max(0.0, f * p - law.p_th) / law.p_th;
}

// Classical RK4 from h(0) = 0 with `sub` steps per 1 us sample interval; rows at 0, 1, ... us.
DepthSeries reference_series(const ThresholdModel& m, const JetRise& rise, const RateLaw& law, int rows, int sub) {
  DepthSeries s;
  double h = 0.0;
  const double dt = 1e-6 / sub;
  for (int i = 0; i < rows; ++i) {
    s.t.push_back(i * 1e-6), s.h.push_back(h);
    for (int j = 0; j < sub; ++j) {
      const double t = i * 1e-6 + j * dt;
      const double k1 = reference_rate(m, rise, law, t, h), k2 = reference_rate(m, rise, law, t + dt / 2, h + dt / 2 * k1);
      const double k3 = reference_rate(m, rise, law, t + dt / 2, h + dt / 2 * k2), k4 = reference_rate(m, rise, law, t + dt, h + dt * k3);
      h += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return s;
}

double sum_sq(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 1; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

}  // namespace

// h_max = x_c (p_core / p_th)^(1/n) - S by hand: 6 mm * 2 - 3 mm = 9 mm at p_th = p_core / 4
// (n = 2); 6 mm * 2 - 8 mm = 4 mm beyond the core (S = 8 mm > x_c, p(0) = 118.125 MPa);
// n = 3 at p_core / 8: 6 mm * 2 - 3 mm again; 0 at and above p(0). Exact up to round-off.
TEST(ThresholdModel, StaticDepthMatchesTheClosedForm) {
  ThresholdModel m{210e6, 6e-3, 2.0, 3e-3};
  EXPECT_NEAR(pipelines::static_depth(m, 52.5e6), 9e-3, 1e-15);
  EXPECT_EQ(pipelines::static_depth(m, 210e6), 0.0);
  EXPECT_EQ(pipelines::static_depth(m, 300e6), 0.0);
  EXPECT_NEAR(pipelines::static_depth(m, 120e6), 6e-3 * std::sqrt(1.75) - 3e-3, 1e-15);
  m.standoff = 8e-3;
  EXPECT_NEAR(m.pressure(0.0), 118.125e6, 1e-6);
  EXPECT_NEAR(pipelines::static_depth(m, 52.5e6), 4e-3, 1e-15);
  EXPECT_EQ(pipelines::static_depth(m, 120e6), 0.0);  // above p(0) = 118.125 MPa
  m = {210e6, 6e-3, 3.0, 3e-3};
  EXPECT_NEAR(pipelines::static_depth(m, 210e6 / 8), 9e-3, 1e-15);
}

// With k far beyond any rate the data could resolve, each capped step lands on the
// quasi-static depth: h(t_i) = h_max at the threshold p_th / f(t_i), exactly.
TEST(ThresholdModel, LargeRateFollowsTheQuasiStaticDepthExactly) {
  const ThresholdModel m{210e6, 6e-3, 2.0, 3e-3};
  const JetRise rise{0.0, 20e-6, false};
  std::vector<double> t;
  for (int i = 0; i <= 30; ++i) t.push_back(i * 1e-6);
  const auto h = pipelines::integrate_depth(m, rise, {1e12, 120e6}, t, 0.0, 300);
  for (size_t i = 0; i < t.size(); ++i) {
    const double f = rise.factor(t[i]);
    EXPECT_EQ(h[i], f > 0 ? pipelines::static_depth(m, 120e6 / f) : 0.0) << "t " << t[i];
  }
  EXPECT_NEAR(h.back(), 6e-3 * std::sqrt(1.75) - 3e-3, 1e-15);
}

// A series from known (k, p_th), integrated by the test's own RK4 at 2000 steps per 1 us sample
// (the fit integrates at 1000 steps over the whole span, i.e. 25 per sample), fitted back with
// the default search and with a coarser p_th grid.
// Tolerance, derived: the fit's integration differs from the reference by e (measured below);
// to first order the least-squares parameters then move by at most |e|_2 / sqrt(lambda_min(J^T J))
// in (ln p_th, ln k), J the sensitivity of h(t_i) to (ln p_th, ln k); doubled for the
// linearisation, plus the search's final bracket widths (FitSettings p_tolerance + k_tolerance).
TEST(ThresholdModel, FitRecoversAKnownRateLawFromAFineStepSeries) {
  struct Case {
    ThresholdModel m;
    JetRise rise;
    RateLaw law;
  };
  const Case cases[] = {{{210e6, 6e-3, 2.0, 3e-3}, {0.0, 20e-6, false}, {300.0, 120e6}},
                        {{218e6, 6.88e-3, 2.2, 3e-3}, {1e-6, 15e-6, true}, {1500.0, 150e6}}};
  pipelines::FitSettings coarse;  // smooth series: 20 p_th nodes per decade suffice (a faster test)
  coarse.p_points_per_decade = 20;
  for (const Case& c : cases) {
    const pipelines::FitSettings set = &c == &cases[0] ? pipelines::FitSettings{} : coarse;
    const DepthSeries s = reference_series(c.m, c.rise, c.law, 41, 2000);
    const auto model = [&](double lp, double lk) {
      return pipelines::integrate_depth(c.m, c.rise, {std::exp(lk), std::exp(lp)}, s.t, 0.0, set.steps);
    };
    const double lp = std::log(c.law.p_th), lk = std::log(c.law.k), d = 1e-4;
    const double e2 = sum_sq(model(lp, lk), s.h);
    const auto hp = model(lp + d, lk), hm = model(lp - d, lk), kp = model(lp, lk + d), km = model(lp, lk - d);
    double a = 0, b = 0, cc = 0;  // J^T J = [[a, b], [b, cc]]
    for (size_t i = 1; i < s.t.size(); ++i) {
      const double jp = (hp[i] - hm[i]) / (2 * d), jk = (kp[i] - km[i]) / (2 * d);
      a += jp * jp, b += jp * jk, cc += jk * jk;
    }
    const double lambda_min = 0.5 * (a + cc) - std::sqrt(0.25 * (a - cc) * (a - cc) + b * b);
    const double lambda_max = 0.5 * (a + cc) + std::sqrt(0.25 * (a - cc) * (a - cc) + b * b);
    ASSERT_GT(lambda_min, 0.0) << "k and p_th must both be identifiable from this series";
    const double tol = 2.0 * std::sqrt(e2 / lambda_min) + set.p_tolerance + set.k_tolerance;
    EXPECT_LT(std::sqrt(e2 / 40.0), 1e-3 * s.h.back()) << "the fit's fixed step must be accurate to 0.1 %";

    const auto fit = pipelines::fit_rate_law(c.m, c.rise, s, set);
    EXPECT_NEAR(std::log(fit.law.p_th), lp, tol) << "p_th " << fit.law.p_th;
    EXPECT_NEAR(std::log(fit.law.k), lk, tol) << "k " << fit.law.k;
    // As good as the true parameters, up to the misfit a search error of the bracket widths adds
    // (lambda_max (p_tolerance + k_tolerance)^2 to the sum of squares).
    const double search = set.p_tolerance + set.k_tolerance;
    EXPECT_LE(fit.rms, std::sqrt((e2 + lambda_max * search * search) / 40.0));
    std::printf("p_th %.9g (ln error %.2e), k %.9g (ln error %.2e), tolerance %.2e, rms %.3g m, %d integrations\n",
                fit.law.p_th, std::log(fit.law.p_th) - lp, fit.law.k, std::log(fit.law.k) - lk, tol, fit.rms,
                fit.evaluations);
    EXPECT_FALSE(fit.k_at_bound);
    EXPECT_FALSE(fit.p_at_bound);
    EXPECT_DOUBLE_EQ(fit.h_max, pipelines::static_depth(c.m, fit.law.p_th));
    ASSERT_EQ(fit.h_fit.size(), s.t.size());
  }
}

TEST(ThresholdModel, BadInputIsRejectedNamingTheProblem) {
  const ThresholdModel m{210e6, 6e-3, 2.0, 3e-3};
  const JetRise rise{0.0, 20e-6, false};
  const DepthSeries good{{0, 1e-6, 2e-6, 3e-6}, {0, 1e-3, 2e-3, 3e-3}};
  EXPECT_NE(message_of<common::ConfigError>([&] { pipelines::fit_rate_law(m, rise, DepthSeries{}); }).find("empty"),
            std::string::npos);
  DepthSeries back = good;
  back.t[2] = 0.5e-6;
  EXPECT_NE(message_of<common::ConfigError>([&] { pipelines::fit_rate_law(m, rise, back); })
                .find("time not strictly increasing at row 2"),
            std::string::npos);
  DepthSeries negative = good;
  negative.h[1] = -1e-3;
  EXPECT_NE(message_of<common::ConfigError>([&] { pipelines::fit_rate_law(m, rise, negative); }).find("row 1"),
            std::string::npos);
  for (double p_core : {0.0, -210e6, std::nan("")}) {
    const ThresholdModel bad{p_core, 6e-3, 2.0, 3e-3};
    EXPECT_NE(message_of<common::ConfigError>([&] { pipelines::fit_rate_law(bad, rise, good); })
                  .find("p_core: expected a positive number [Pa]"),
              std::string::npos);
  }
  const DepthSeries flat{{0, 1e-6, 2e-6, 3e-6}, {0, 0, 1e-3, 1e-3}};
  EXPECT_NE(message_of<common::NumericsError>([&] { pipelines::fit_rate_law(m, rise, flat); })
                .find("2 rows of nonzero depth"),
            std::string::npos);
  EXPECT_NE(message_of<common::ConfigError>([&] { pipelines::static_depth(m, 0.0); }).find("p_th"), std::string::npos);
}

// A run directory without its files names the missing one; a crater.csv without the depth column
// names the column.
TEST(ThresholdModel, CrossCheckNamesMissingFilesAndColumns) {
  const fs::path run = fs::temp_directory_path() / "jetgroove_threshold_missing";
  fs::remove_all(run);
  EXPECT_NE(message_of<common::IoError>([&] { pipelines::threshold_cross_check(run); }).find("fdem/crater.csv"),
            std::string::npos);
  common::write_file_atomic(run / "fdem" / "crater.csv", "time_s,width_m\n0,0\n");
  EXPECT_NE(message_of<common::IoError>([&] { pipelines::threshold_cross_check(run); })
                .find("coupling/boundary_table.h5: not found"),
            std::string::npos);
  EXPECT_NE(message_of<common::IoError>([&] { pipelines::read_depth_series(run / "fdem" / "crater.csv"); })
                .find("\"max_depth_m\""),
            std::string::npos);
  fs::remove_all(run);
}

// End to end on a small run directory: a boundary table whose fit record is PHYSICS.md's law and
// a crater history from a known rate law. The brackets are the closed form at the fitted p_th.
TEST(ThresholdModel, CrossCheckOfARunDirectoryBracketsTheFdemDepth) {
  const fs::path run = fs::temp_directory_path() / "jetgroove_threshold_run";
  fs::remove_all(run);
  coupling::BoundaryTable t;
  t.r = {0.0, 1e-3};
  t.s = {3e-3, 1e-2};
  t.dp = {210e6, 0.0, 75e6, 0.0};
  t.back_pressure = 20e6, t.nozzle_height = 3e-3, t.nozzle_diameter = 1e-3;
  t.time.t_ramp = 20e-6;
  t.fit.shape = "quadratic_force", t.fit.p_core = 210e6, t.fit.x_c = 6e-3, t.fit.n = 2.0;
  coupling::write_boundary_table(run / "coupling" / "boundary_table.h5", t);
  const ThresholdModel m{210e6, 6e-3, 2.0, 3e-3};
  const DepthSeries s = reference_series(m, {0.0, 20e-6, false}, {300.0, 120e6}, 41, 200);
  std::string csv = "time_s,max_depth_m,width_m\n";
  for (size_t i = 0; i < s.t.size(); ++i) csv += std::to_string(s.t[i]) + "," + std::to_string(s.h[i]) + ",0\n";
  common::write_file_atomic(run / "fdem" / "crater.csv", csv);

  pipelines::FitSettings coarse;  // a smooth series: 20 nodes per decade are plenty (faster test)
  coarse.p_points_per_decade = 20;
  const auto c = pipelines::threshold_cross_check(run, coarse);
  EXPECT_NEAR(c.fit.law.p_th, 120e6, 0.01 * 120e6);  // the CSV's 6 digits and 200 steps per sample
  const double p = c.fit.law.p_th;
  EXPECT_NEAR(c.physics.h_s3, 6e-3 * std::sqrt(210e6 / p) - 3e-3, 1e-15);
  EXPECT_NEAR(c.physics.h_s4, 6e-3 * std::sqrt(210e6 / p) - 4e-3, 1e-15);
  EXPECT_NEAR(c.table.h_s3, c.physics.h_s3, 1e-15);  // the same law in the table
  EXPECT_DOUBLE_EQ(c.fdem_depth, std::stod(std::to_string(s.h.back())));
  // The series ends 20 us after the ramp, short of the static depth: below h(S = 3 mm) and
  // above h(S = 4 mm) = h(S = 3 mm) - 1 mm.
  EXPECT_TRUE(c.physics.inside);
  const std::string yaml = pipelines::threshold_yaml(c);
  EXPECT_NE(yaml.find("p_th_Pa: "), std::string::npos);
  EXPECT_NE(yaml.find("fdem_depth_inside: true"), std::string::npos);
  EXPECT_EQ(pipelines::threshold_csv_header().find("run,standoff_m,"), 0u);
  fs::remove_all(run);
}
