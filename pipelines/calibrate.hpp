// `jetgroove calibrate`: fits one numeric case input (DI by default) so that a crater output
// (maximum depth by default) hits a target value or range, by a safeguarded bracketing search
// over pipeline runs; the uncertainty comes from the scatter of the per-seed solutions.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace jetgroove::pipelines {

// One evaluated input value: the output of every seed's run, in seed order.
struct CalibrationPoint {
  double x = 0.0;
  std::vector<double> values;
  double mean() const;
};

struct CalibrationResult {
  double value = 0.0;        // input where the seed-mean output crosses the target
  double uncertainty = 0.0;  // sample std of the per-seed crossings (bracket half-width if 1 seed)
  double bracket_lo = 0.0, bracket_hi = 0.0;  // last bracket of the search
  std::vector<double> per_seed;  // each seed's own crossing (NaN where not bracketed)
  std::vector<CalibrationPoint> points;  // in evaluation order
  bool in_range = false;  // range target: a point's mean fell inside it
};

// Output of every seed at input x.
using CalibrationEvaluator = std::function<std::vector<double>(double x)>;

struct SearchSettings {
  double lo = 0.0, hi = 1.0;              // input bounds (must bracket the target)
  double target_lo = 0.0, target_hi = 0.0;  // target range (equal for a point target)
  double x_tolerance = 0.01;              // stop when the bracket is narrower [input units]
  int max_evaluations = 12;               // including the two bounds
};

// Safeguarded regula falsi (Illinois) on the seed-mean output minus the target midpoint.
// Assumes the mean output is monotone in x between the bounds; throws NumericsError naming
// both end values if the bounds do not bracket the target.
CalibrationResult bracket_search(const CalibrationEvaluator& eval, const SearchSettings& s);

common::KeySpec calibrate_schema();

// Reads CALIB.yaml, runs the search with `jobs` concurrent pipeline runs (cached stages are
// shared) and writes runs/<name>/calibration.{csv,yaml,png}. Returns the result.
CalibrationResult run_calibration(const std::filesystem::path& file, const std::filesystem::path& runs_dir,
                                  int jobs, const std::string& jetgroove_binary);

}  // namespace jetgroove::pipelines
