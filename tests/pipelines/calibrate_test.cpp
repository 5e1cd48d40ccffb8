// The bracketing search of `jetgroove calibrate` (issue 11, point 3) on analytic "models"
// whose crossing is known exactly, and the calibration file's validation.
#include "pipelines/calibrate.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/config.hpp"
#include "common/error.hpp"
#include "pipelines/sweep.hpp"

namespace jp = jetgroove::pipelines;

namespace {

jp::SearchSettings point_target(double lo, double hi, double target) {
  jp::SearchSettings s;
  s.lo = lo;
  s.hi = hi;
  s.target_lo = s.target_hi = target;
  s.x_tolerance = 1e-3 * (hi - lo);
  s.max_evaluations = 30;
  return s;
}

}  // namespace

// A smooth monotone (nonlinear) output: regula falsi converges to the root within the bracket
// tolerance; the root of 4 mm * (x / 0.3)^1.5 = 3 mm is x = 0.3 * 0.75^(2/3).
TEST(Calibrate, FindsTheCrossingOfAMonotoneOutput) {
  const auto eval = [](double x) { return std::vector<double>{4e-3 * std::pow(x / 0.3, 1.5)}; };
  const jp::CalibrationResult r = jp::bracket_search(eval, point_target(0.05, 0.95, 3e-3));
  const double exact = 0.3 * std::pow(0.75, 2.0 / 3.0);
  // Tolerance: the bracket stops at 1e-3 of the bounds width; the secant inside it is closer.
  EXPECT_NEAR(r.value, exact, 0.9e-3);
  EXPECT_LE(r.bracket_lo, exact);
  EXPECT_GE(r.bracket_hi, exact);
  EXPECT_LT(r.points.size(), 30u);  // converged, did not run out of evaluations
}

// Decreasing outputs work the same way (the search only uses the sign change).
TEST(Calibrate, HandlesADecreasingOutput) {
  const auto eval = [](double x) { return std::vector<double>{1.0 - x * x}; };
  const jp::CalibrationResult r = jp::bracket_search(eval, point_target(0.0, 1.0, 0.75));
  EXPECT_NEAR(r.value, 0.5, 1e-3);
}

// Seeds shift the output by d_k: seed k crosses at x = t - d_k, so the per-seed crossings are
// exact and their sample std is the std of the shifts; the mean curve crosses at t - mean(d).
TEST(Calibrate, UncertaintyIsTheScatterOfThePerSeedCrossings) {
  const std::vector<double> d{-0.02, 0.0, 0.01, 0.03};
  const auto eval = [&](double x) {
    std::vector<double> v;
    for (double dk : d) v.push_back(x + dk);
    return v;
  };
  const jp::CalibrationResult r = jp::bracket_search(eval, point_target(0.0, 1.0, 0.4));
  ASSERT_EQ(r.per_seed.size(), d.size());
  for (size_t k = 0; k < d.size(); ++k) EXPECT_NEAR(r.per_seed[k], 0.4 - d[k], 1e-12);  // linear: exact
  const double mean_d = (d[0] + d[1] + d[2] + d[3]) / 4.0;
  double ss = 0;
  for (double dk : d) ss += (dk - mean_d) * (dk - mean_d);
  EXPECT_NEAR(r.uncertainty, std::sqrt(ss / 3.0), 1e-12);
  EXPECT_NEAR(r.value, 0.4 - mean_d, 1e-12);
}

// A range target stops at the first input whose mean lands inside the range.
TEST(Calibrate, RangeTargetStopsOnceInside) {
  int calls = 0;
  const auto eval = [&](double x) {
    ++calls;
    return std::vector<double>{10.0 * x};
  };
  jp::SearchSettings s = point_target(0.0, 1.0, 0.0);
  s.target_lo = 2.0;
  s.target_hi = 6.0;
  const jp::CalibrationResult r = jp::bracket_search(eval, s);
  EXPECT_TRUE(r.in_range);
  EXPECT_GE(10.0 * r.value, 2.0);
  EXPECT_LE(10.0 * r.value, 6.0);
  EXPECT_EQ(calls, 3);  // two bounds, then the secant point 0.4 lands inside
}

TEST(Calibrate, UnbracketedTargetIsANumericsErrorNamingBothEnds) {
  const auto eval = [](double x) { return std::vector<double>{x}; };
  try {
    jp::bracket_search(eval, point_target(0.1, 0.5, 2.0));
    FAIL() << "expected a NumericsError";
  } catch (const jetgroove::common::NumericsError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("do not bracket the target 2"), std::string::npos) << m;
    EXPECT_NE(m.find("0.1 at 0.1"), std::string::npos) << m;
    EXPECT_NE(m.find("0.5 at 0.5"), std::string::npos) << m;
  }
}

TEST(Calibrate, FileNeedsExactlyOneOfTargetAndRange) {
  const std::string text =
      "calibrate:\n  name: c\n  base: cases/demo\n  bounds: [0.1, 0.9]\n  target: 0.003\n  range: [0.002, 0.006]\n";
  const jetgroove::common::Config cfg = jetgroove::common::Config::parse(text, "calib.yaml", jp::calibrate_schema());
  // Schema-level parse succeeds; the cross-field rule is checked by run_calibration.
  EXPECT_TRUE(cfg.root().map("calibrate").has("target"));
  const std::string dir = ::testing::TempDir() + "/calib_both";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/calib.yaml") << text;
  try {
    jp::run_calibration(dir + "/calib.yaml", dir + "/runs", 1, "/bin/false");
    FAIL() << "expected a ConfigError";
  } catch (const jetgroove::common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one of target and range"), std::string::npos) << e.what();
  }
}

// Issue 11, point 3: a synthetic target made by the model itself (the seed-mean count of broken
// joints of the small granite case at DI 0.5) is recovered by `jetgroove calibrate` within the
// seed scatter (2 sigma of the per-seed crossings; the scatter is what the data can resolve).
// Broken joints, not depth: the 3 x 3 x 1.5 mm block's crater reaches its floor at every DI
// (depth 2 mm from DI 0.2 to 0.8), so depth cannot discriminate here; the count grows with DI.
TEST(CalibrateEndToEnd, RecoversTheDefectIntensityOfASyntheticTarget) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "jetgroove_calibrate_e2e";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path base = fs::absolute("tests/pipelines/calib_tiny");
  std::ofstream(dir / "target.yaml") << "sweep:\n  name: target\n  base: " << base.string()
                                     << "\n  parameters:\n    - {key: fdem.granite.defect_intensity, values: [\"0.5\"]}\n"
                                        "    - {key: fdem.granite.seed, values: [\"1\", \"2\"]}\n";
  jp::Sweep target = jp::load_sweep(dir / "target.yaml", dir / "runs");
  target.last_stage = "fdem";
  jp::expand_sweep(target);
  jp::run_sweep_local(target, 2, JETGROOVE_BINARY);
  double mean = 0.0;
  for (const auto& v : target.variants)
    mean += YAML::LoadFile((dir / "runs" / "target" / v.name / "fdem" / "crater.yaml").string())["broken_joints"]
                .as<double>() / 2.0;
  ASSERT_GT(mean, 0.0) << "the case must crack at DI 0.5 for the test to mean anything";
  std::ofstream(dir / "calib.yaml") << "calibrate:\n  name: di\n  base: " << base.string()
                                    << "\n  bounds: [0.1, 0.9]\n  output: broken_joints\n  target: " << mean
                                    << "\n  seeds: [\"1\", \"2\"]\n  max_runs: 7\n";
  const jp::CalibrationResult r = jp::run_calibration(dir / "calib.yaml", dir / "runs", 2, JETGROOVE_BINARY);
  std::printf("target %.1f broken joints: calibrated DI %.4f +- %.4f\n", mean, r.value, r.uncertainty);
  EXPECT_GT(r.uncertainty, 0.0);
  EXPECT_NEAR(r.value, 0.5, 2.0 * r.uncertainty) << "uncertainty " << r.uncertainty;
  for (const char* f : {"calibration.csv", "calibration.yaml", "calibration.png"})
    EXPECT_TRUE(fs::exists(dir / "runs" / "di" / f)) << f;
  fs::remove_all(dir);
}
