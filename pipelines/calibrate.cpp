// Bracketing calibration of one case input against a crater output (see calibrate.hpp).
#include "pipelines/calibrate.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "common/plot.hpp"
#include "pipelines/case_file.hpp"
#include "pipelines/sweep.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;
using common::cat;
using common::KeySpec;

double CalibrationPoint::mean() const {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Linear crossing of `level` between (x0, y0) and (x1, y1), whose y straddle it.
double crossing(double x0, double y0, double x1, double y1, double level) {
  return y1 == y0 ? 0.5 * (x0 + x1) : x0 + (level - y0) * (x1 - x0) / (y1 - y0);
}

// Seed k's crossing of `level` over the evaluated points sorted by x: the straddling
// interval nearest `near` (NaN if that seed's outputs never straddle the level).
double seed_crossing(std::vector<CalibrationPoint> pts, size_t k, double level, double near) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  double best = kNaN;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const double y0 = pts[i].values[k] - level, y1 = pts[i + 1].values[k] - level;
    if ((y0 > 0) == (y1 > 0) && y0 != 0.0) continue;
    const double c = crossing(pts[i].x, pts[i].values[k], pts[i + 1].x, pts[i + 1].values[k], level);
    if (std::isnan(best) || std::abs(c - near) < std::abs(best - near)) best = c;
  }
  return best;
}

double sample_std(const std::vector<double>& v) {
  std::vector<double> ok;
  for (double x : v)
    if (std::isfinite(x)) ok.push_back(x);
  if (ok.size() < 2) return kNaN;
  const double m = std::accumulate(ok.begin(), ok.end(), 0.0) / static_cast<double>(ok.size());
  double ss = 0.0;
  for (double x : ok) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(ok.size() - 1));
}

}  // namespace

CalibrationResult bracket_search(const CalibrationEvaluator& eval, const SearchSettings& s) {
  CalibrationResult r;
  const double level = 0.5 * (s.target_lo + s.target_hi);
  double in_range_x = kNaN;  // first input whose mean output fell inside a target range
  auto evaluate = [&](double x) {
    r.points.push_back({x, eval(x)});
    const double m = r.points.back().mean();
    if (!std::isfinite(m)) throw common::NumericsError(cat("calibrate: output at ", x, " is not finite"));
    if (!r.in_range && s.target_hi > s.target_lo && m >= s.target_lo && m <= s.target_hi) {
      r.in_range = true;
      in_range_x = x;
    }
    return m - level;
  };
  double a = s.lo, b = s.hi;
  double ga = evaluate(a), gb = evaluate(b);
  if ((ga > 0) == (gb > 0) && ga != 0.0 && gb != 0.0)
    throw common::NumericsError(cat("calibrate: the bounds [", a, ", ", b, "] do not bracket the target ", level,
                                    ": mean output ", ga + level, " at ", a, " and ", gb + level, " at ", b,
                                    "; widen the bounds or change the target"));
  int side = 0;  // Illinois: halve the retained end's value when the same end survives twice
  while (static_cast<int>(r.points.size()) < s.max_evaluations && b - a > s.x_tolerance && ga != 0.0 &&
         gb != 0.0 && !r.in_range) {
    const double w = b - a;
    // Regula falsi, kept inside the middle 80 % of the bracket so noise cannot stall it.
    const double x = std::clamp(crossing(a, ga, b, gb, 0.0), a + 0.1 * w, b - 0.1 * w);
    const double gx = evaluate(x);
    if ((gx > 0) == (ga > 0)) {
      a = x, ga = gx;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      b = x, gb = gx;
      if (side == +1) ga *= 0.5;
      side = +1;
    }
  }
  // The fitted value: the crossing of the seed means between the final bracket ends.
  const auto mean_at = [&](double x) {
    for (const auto& p : r.points)
      if (p.x == x) return p.mean();
    return kNaN;
  };
  r.bracket_lo = a;
  r.bracket_hi = b;
  r.value = crossing(a, mean_at(a), b, mean_at(b), level);
  if (r.in_range) r.value = in_range_x;  // a range target is met there; no need to search on
  const size_t n_seeds = r.points.front().values.size();
  for (size_t k = 0; k < n_seeds; ++k) r.per_seed.push_back(seed_crossing(r.points, k, level, r.value));
  r.uncertainty = n_seeds > 1 ? sample_std(r.per_seed) : 0.5 * (b - a);
  return r;
}

KeySpec calibrate_schema() {
  KeySpec root = KeySpec::map("", "A calibration of one case input against a crater output");
  root.add(KeySpec::map(
      "calibrate", "What to fit, to what, over which seeds",
      {KeySpec::string("name", "calibration name: runs go to runs/<name>/x-<value>/<variant>/"),
       KeySpec::string("base", "base case: a case directory or case.yaml, relative to this file"),
       KeySpec::string("key", "dotted case-file key of the fitted input").def("fdem.granite.defect_intensity"),
       KeySpec::number_list("bounds", "", "input bounds [lo, hi] that bracket the target").length(2),
       KeySpec::string("output", "crater.yaml key of the matched output").def("max_depth_m"),
       KeySpec::number("target", "", "target output value (SI, as in crater.yaml)").optional(),
       KeySpec::number_list("range", "", "target output range [lo, hi] (instead of target)").length(2).optional(),
       KeySpec::string("seed_key", "dotted case-file key of the microstructure seed").def("fdem.granite.seed"),
       KeySpec::string_list("seeds", "seed values; each input value runs once per seed").def("[1]"),
       KeySpec::number("tolerance", "", "stop when the bracket is narrower than this fraction of the bounds")
           .def("0.02")
           .positive(),
       KeySpec::integer("max_runs", "most input values evaluated (each over all seeds)").def("10").min(3)}));
  return root;
}

namespace {

struct CalibrationFile {
  std::string name, key, output, seed_key;
  fs::path base;
  std::vector<std::string> seeds;
  SearchSettings search;
};

CalibrationFile read_calibration(const fs::path& file) {
  const common::Config cfg = common::Config::load(file, calibrate_schema());
  const auto c = cfg.root().map("calibrate");
  CalibrationFile f;
  f.name = c.string("name");
  f.key = c.string("key");
  f.output = c.string("output");
  f.seed_key = c.string("seed_key");
  f.seeds = c.strings("seeds");
  const auto& bounds = c.numbers("bounds");
  if (!(bounds[0] < bounds[1])) c.fail("bounds", "expected lo < hi");
  f.search.lo = bounds[0];
  f.search.hi = bounds[1];
  if (c.has("target") == c.has("range")) c.fail("target", "give exactly one of target and range");
  if (c.has("target")) {
    f.search.target_lo = f.search.target_hi = c.number("target");
  } else {
    const auto& rg = c.numbers("range");
    if (!(rg[0] < rg[1])) c.fail("range", "expected lo < hi");
    f.search.target_lo = rg[0];
    f.search.target_hi = rg[1];
  }
  f.search.x_tolerance = c.number("tolerance") * (bounds[1] - bounds[0]);
  f.search.max_evaluations = static_cast<int>(c.integer("max_runs"));
  f.base = fs::absolute(resolve_case_path((file.parent_path() / c.string("base")).string()));
  return f;
}

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// One input value: a generated sweep over the seeds (kept as sweep.yaml, rerunnable alone).
std::vector<double> run_point(const CalibrationFile& f, double x, const fs::path& runs_dir, int jobs,
                              const std::string& bin) {
  const std::string name = f.name + "/x-" + fmt(x);
  std::ostringstream y;
  y << "# generated by jetgroove calibrate\nsweep:\n  name: \"" << name << "\"\n  base: \"" << f.base.string()
    << "\"\n  metrics: [\"" << f.output << "\"]\n  parameters:\n    - key: " << f.key << "\n      values: [\""
    << fmt(x) << "\"]\n    - key: " << f.seed_key << "\n      values: [";
  for (size_t i = 0; i < f.seeds.size(); ++i) y << (i ? ", " : "") << "\"" << f.seeds[i] << "\"";
  y << "]\n";
  const fs::path sweep_file = runs_dir / name / "sweep.yaml";
  common::write_file_atomic(sweep_file, y.str());
  Sweep s = load_sweep(sweep_file, runs_dir);
  s.last_stage = "fdem";  // the crater metrics are all it needs; no report per run
  expand_sweep(s);
  run_sweep_local(s, jobs, bin);
  std::vector<double> out;
  for (const auto& v : s.variants) {
    const fs::path crater = runs_dir / name / v.name / "fdem" / "crater.yaml";
    const YAML::Node doc = YAML::LoadFile(crater.string());
    if (!doc[f.output] || !doc[f.output].IsScalar())
      throw common::ConfigError(cat("calibrate: ", crater.string(), " has no scalar \"", f.output,
                                    "\" (calibrate.output must name a crater.yaml key)"));
    out.push_back(doc[f.output].as<double>());
  }
  common::log_info("calibrate") << f.key << " = " << fmt(x) << ": " << f.output << " mean "
                                << CalibrationPoint{x, out}.mean();
  return out;
}

void write_outputs(const CalibrationFile& f, const CalibrationResult& r, const fs::path& dir) {
  std::ostringstream csv;
  csv.precision(10);
  csv << f.key << "," << f.seed_key << "," << f.output << "\n";
  for (const auto& p : r.points)
    for (size_t k = 0; k < p.values.size(); ++k) csv << p.x << "," << f.seeds[k] << "," << p.values[k] << "\n";
  common::write_file_atomic(dir / "calibration.csv", csv.str());
  YAML::Emitter y;
  y.SetDoublePrecision(10);
  y << YAML::BeginMap << YAML::Key << "key" << YAML::Value << f.key << YAML::Key << "output" << YAML::Value
    << f.output << YAML::Key << "target" << YAML::Value << YAML::Flow << YAML::BeginSeq << f.search.target_lo
    << f.search.target_hi << YAML::EndSeq << YAML::Key << "value" << YAML::Value << r.value << YAML::Key
    << "uncertainty" << YAML::Value << r.uncertainty << YAML::Key << "bracket" << YAML::Value << YAML::Flow
    << YAML::BeginSeq << r.bracket_lo << r.bracket_hi << YAML::EndSeq << YAML::Key << "in_range" << YAML::Value
    << r.in_range << YAML::Key << "per_seed" << YAML::Value << YAML::BeginMap;
  for (size_t k = 0; k < r.per_seed.size(); ++k) y << YAML::Key << f.seeds[k] << YAML::Value << r.per_seed[k];
  y << YAML::EndMap << YAML::Key << "evaluations" << YAML::Value << static_cast<int>(r.points.size())
    << YAML::EndMap;
  common::write_file_atomic(dir / "calibration.yaml", std::string(y.c_str()) + "\n");
  common::PlotSpec spec{cat(f.name, ": ", f.output, " vs ", f.key), f.key, f.output, false, false, {}};
  std::vector<CalibrationPoint> pts = r.points;
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  common::PlotSeries mean{"seed mean", {}, {}, "o-"}, target{"target", {}, {}, "--"};
  for (size_t k = 0; k < f.seeds.size(); ++k) {
    common::PlotSeries seed{"seed " + f.seeds[k], {}, {}, "x"};
    for (const auto& p : pts) seed.x.push_back(p.x), seed.y.push_back(p.values[k]);
    spec.series.push_back(seed);
  }
  for (const auto& p : pts) mean.x.push_back(p.x), mean.y.push_back(p.mean());
  target.x = {f.search.lo, f.search.hi};
  const double level = 0.5 * (f.search.target_lo + f.search.target_hi);
  target.y = {level, level};
  spec.series.push_back(mean);
  spec.series.push_back(target);
  common::plot_png(dir / "calibration.png", spec);
}

}  // namespace

CalibrationResult run_calibration(const fs::path& file, const fs::path& runs_dir, int jobs, const std::string& bin) {
  const CalibrationFile f = read_calibration(file);
  common::log_info("calibrate") << f.name << ": fit " << f.key << " in [" << f.search.lo << ", " << f.search.hi
                                << "] so that " << f.output << " hits " << f.search.target_lo
                                << (f.search.target_hi > f.search.target_lo ? cat("..", f.search.target_hi) : "")
                                << " over " << f.seeds.size() << " seed(s)";
  const CalibrationResult r =
      bracket_search([&](double x) { return run_point(f, x, runs_dir, jobs, bin); }, f.search);
  write_outputs(f, r, runs_dir / f.name);
  common::log_info("calibrate") << f.key << " = " << r.value << " +- " << r.uncertainty << " (" << r.points.size()
                                << " values, " << (runs_dir / f.name / "calibration.yaml").string() << ")";
  return r;
}

}  // namespace jetgroove::pipelines
