// Threshold model of PHYSICS.md section 5, the rate-law fit to an FDEM crater history and the
// cross-check of a run directory (jetgroove threshold, the report's cross-check section).
#include "pipelines/threshold_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>

#include "common/error.hpp"
#include "common/log.hpp"
#include "coupling/table/boundary_table.hpp"

namespace jetgroove::pipelines {

namespace fs = std::filesystem;
using common::cat;

namespace {

// PHYSICS.md section 5's round values of the benchmark jet (n = 2 there).
constexpr double kPhysicsCore = 210e6;    // [Pa]
constexpr double kPhysicsCoreLength = 6e-3;  // [m]
constexpr double kPhysicsExponent = 2.0;  // [-]
constexpr double kStandoffModel = 3e-3;   // [m] the benchmark model's standoff
constexpr double kStandoffLab = 4e-3;     // [m] the experiments' standoff

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string fixed(double v, int decimals) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace

double ThresholdModel::pressure(double h) const {
  const double s = standoff + h;
  return s <= x_c ? p_core : p_core * std::pow(x_c / s, n);  // inside the core no pow (the fit's hot path)
}

void validate(const ThresholdModel& m, const std::string& where) {
  auto positive = [&](double v, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v > 0))
      throw common::ConfigError(cat(where, ": ", name, ": expected a positive number [", unit, "], got ", g(v)));
  };
  positive(m.p_core, "p_core", "Pa");
  positive(m.x_c, "x_c", "m");
  positive(m.n, "n", "-");
  if (!(std::isfinite(m.standoff) && m.standoff >= 0))
    throw common::ConfigError(cat(where, ": standoff: expected a number >= 0 [m], got ", g(m.standoff)));
}

double static_depth(const ThresholdModel& m, double p_th) {
  if (!(std::isfinite(p_th) && p_th > 0))
    throw common::ConfigError(cat("threshold model: p_th: expected a positive number [Pa] (no finite depth "
                                  "otherwise), got ", g(p_th)));
  if (p_th >= m.pressure(0.0)) return 0.0;
  return std::max(0.0, m.x_c * std::pow(m.p_core / p_th, 1.0 / m.n) - m.standoff);
}

double JetRise::factor(double t) const {
  const double x = t - t_start;
  if (!(x > 0)) return 0.0;
  if (t_ramp <= 0 || x >= t_ramp) return 1.0;
  const double u = x / t_ramp;
  return smoothstep ? u * u * (3.0 - 2.0 * u) : u;
}

DepthSeries read_depth_series(const fs::path& crater_csv) {
  std::ifstream in(crater_csv);
  if (!in) throw common::IoError(cat(crater_csv.string(), ": cannot open (the fdem stage writes it)"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw common::IoError(cat(crater_csv.string(), ":1: expected a column \"", name, "\" in the header"));
    return size_t(it - header.begin());
  };
  const size_t ct = column("time_s"), ch = column("max_depth_m");
  DepthSeries s;
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) cells.push_back(v);
    auto value = [&](size_t c, const char* name) {
      char* end = nullptr;
      const double v = c < cells.size() ? std::strtod(cells[c].c_str(), &end) : 0.0;
      if (c >= cells.size() || end == cells[c].c_str() || *end != '\0')
        throw common::IoError(cat(crater_csv.string(), ":", lineno, ": ", name, ": expected a number"));
      return v;
    };
    s.t.push_back(value(ct, "time_s"));
    s.h.push_back(value(ch, "max_depth_m"));
  }
  return s;
}

int nonzero_depth_rows(const DepthSeries& s) {
  return int(std::count_if(s.h.begin(), s.h.end(), [](double h) { return h > 0; }));
}

namespace {

// Depth where the rate vanishes at time t: p(h) = p_th / f(t). It never decreases while the
// jet rises, which is what makes the cap of rk4_step exact.
double quasi_static_depth(const ThresholdModel& m, const JetRise& rise, double p_th, double t) {
  const double f = rise.factor(t);
  return f > 0 ? static_depth(m, p_th / f) : 0.0;
}

double rate(const ThresholdModel& m, const JetRise& rise, const RateLaw& law, double t, double h) {
  return law.k * std::max(0.0, rise.factor(t) * m.pressure(h) - law.p_th) / law.p_th;
}

// Classical RK4, then capped. The rate is >= 0 and vanishes at the quasi-static depth
// h_qs(t), which does not decrease for a rising jet, so the exact solution never exceeds
// max(h(t_n), h_qs(t)): the cap removes only overshoot the true solution cannot have. Without it
// explicit RK4 overshoots once dt k n / (S + h) > ~2.8; with it any k is stable and k -> inf
// gives h = h_qs(t), the quasi-static limit, exactly.
double rk4_step(const ThresholdModel& m, const JetRise& rise, const RateLaw& law, double t, double t_next,
                double h) {
  const double dt = t_next - t;
  const double k1 = rate(m, rise, law, t, h);
  const double k2 = rate(m, rise, law, t + 0.5 * dt, h + 0.5 * dt * k1);
  const double k3 = rate(m, rise, law, t + 0.5 * dt, h + 0.5 * dt * k2);
  const double k4 = rate(m, rise, law, t_next, h + dt * k3);
  const double next = h + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  // p decreases with depth, so f p(next) > p_th means next is still above h_qs: no cap needed
  // (saves the pow of h_qs on most steps).
  if (rise.factor(t_next) * m.pressure(next) > law.p_th) return next;
  return std::min(next, std::max(h, quasi_static_depth(m, rise, law.p_th, t_next)));
}

}  // namespace

std::vector<double> integrate_depth(const ThresholdModel& m, const JetRise& rise, const RateLaw& law,
                                    const std::vector<double>& times, double h0, int steps) {
  std::vector<double> out(times.size(), h0);
  if (times.size() < 2) return out;
  const double dt_max = (times.back() - times.front()) / std::max(1, steps);
  double h = h0;
  for (size_t i = 1; i < times.size(); ++i) {
    const double a = times[i - 1], span = times[i] - a;
    // Sub-steps land on every sample time; the 1e-9 keeps round-off from adding a step.
    const int n = std::max(1, int(std::ceil(span / dt_max * (1.0 - 1e-9))));
    const double dt = span / n;
    for (int j = 0; j < n; ++j) h = rk4_step(m, rise, law, a + j * dt, j + 1 == n ? times[i] : a + (j + 1) * dt, h);
    out[i] = h;
  }
  return out;
}

namespace {

void validate_series(const DepthSeries& s) {
  const std::string where = "threshold fit: depth series";
  if (s.t.empty()) throw common::ConfigError(where + ": empty (expected crater rows of time_s, max_depth_m)");
  if (s.t.size() != s.h.size())
    throw common::ConfigError(cat(where, ": ", s.t.size(), " times but ", s.h.size(), " depths"));
  for (size_t i = 0; i < s.t.size(); ++i) {
    if (!std::isfinite(s.t[i]) || !(std::isfinite(s.h[i]) && s.h[i] >= 0))
      throw common::ConfigError(cat(where, ": row ", i, ": expected a finite time and a depth >= 0 [m], got t ",
                                    g(s.t[i]), " s, h ", g(s.h[i]), " m"));
    if (i > 0 && !(s.t[i] > s.t[i - 1]))
      throw common::ConfigError(cat(where, ": time not strictly increasing at row ", i, " (", g(s.t[i - 1]),
                                    " s, then ", g(s.t[i]), " s)"));
  }
  if (nonzero_depth_rows(s) < 3)
    throw common::NumericsError(cat(where, ": ", nonzero_depth_rows(s), " rows of nonzero depth out of ", s.t.size(),
                                    "; the fit needs at least 3 (p_th is not determined otherwise)"));
}

void validate_rise(const JetRise& r) {
  if (!std::isfinite(r.t_start) || !(std::isfinite(r.t_ramp) && r.t_ramp >= 0))
    throw common::ConfigError(cat("threshold fit: jet rise: expected a finite start and a ramp >= 0 [s], got ",
                                  g(r.t_start), ", ", g(r.t_ramp)));
}

// Golden-section minimum of f on [a, b] down to a bracket of width tol: {x, f(x)}.
template <class F>
std::pair<double, double> golden(F&& f, double a, double b, double tol) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a), d = a + ratio * (b - a), fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc <= fd) {
      b = d, d = c, fd = fc, c = b - ratio * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + ratio * (b - a), fd = f(d);
    }
  }
  return fc <= fd ? std::make_pair(c, fc) : std::make_pair(d, fd);
}

// Minimum of f over the nodes x0 + j dx (j = 0..count-1), refined by golden section between
// the neighbours of the best node (the grid guards against a second local minimum, the
// golden section gives the resolution). Returns {x, f(x), best node index}.
template <class F>
std::tuple<double, double, int> grid_then_golden(F&& f, double x0, double dx, int count, double tol) {
  int best = 0;
  double f_best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < count; ++j) {
    const double v = f(x0 + j * dx);
    if (v < f_best) best = j, f_best = v;  // strict: the first of equal nodes wins (deterministic)
  }
  const double lo = x0 + std::max(0, best - 1) * dx, hi = x0 + std::min(count - 1, best + 1) * dx;
  const auto [x, fx] = golden(f, lo, hi, tol);
  if (fx < f_best) return {x, fx, best};
  return {x0 + best * dx, f_best, best};
}

// One fit: the data, the model and the counters shared by the nested searches.
struct Fitter {
  const ThresholdModel& m;
  const JetRise& rise;
  const DepthSeries& s;
  const FitSettings& set;
  int evaluations = 0;

  double sse(double ln_k, double ln_p) {
    ++evaluations;
    const auto h = integrate_depth(m, rise, {std::exp(ln_k), std::exp(ln_p)}, s.t, s.h[0], set.steps);
    double sum = 0;
    for (size_t i = 1; i < h.size(); ++i) sum += (h[i] - s.h[i]) * (h[i] - s.h[i]);
    return sum;
  }
  double k_lo() const { return std::log(m.x_c / (s.t.back() - s.t.front())) - set.k_decades_below * std::log(10.0); }
  double k_step() const { return std::log(10.0) / set.k_points_per_decade; }
  int k_count() const {
    return int(std::lround((set.k_decades_below + set.k_decades_above) * set.k_points_per_decade)) + 1;
  }
  // Best ln k at this p_th: {ln k, sse}.
  std::pair<double, double> best_k(double ln_p) {
    const auto [x, fx, node] = grid_then_golden([&](double lk) { return sse(lk, ln_p); }, k_lo(), k_step(), k_count(),
                                                set.k_tolerance);
    (void)node;
    return {x, fx};
  }
};

}  // namespace

ThresholdFit fit_rate_law(const ThresholdModel& m, const JetRise& rise, const DepthSeries& series,
                          const FitSettings& set) {
  validate(m, "threshold fit: model");
  validate_rise(rise);
  validate_series(series);
  if (set.steps < 1 || set.p_points_per_decade < 1 || set.k_points_per_decade < 1 || !(set.p_decades > 0))
    throw common::ConfigError("threshold fit: settings: expected steps, points per decade >= 1 and p_decades > 0");
  Fitter fit{m, rise, series, set};
  // p_th above p(0) erodes nothing at any time (f <= 1): the grid ends at p(0).
  const double p_step = std::log(10.0) / set.p_points_per_decade;
  const int p_count = int(std::lround(set.p_decades * set.p_points_per_decade)) + 1;
  const double p_lo = std::log(m.pressure(0.0)) - (p_count - 1) * p_step;
  const auto [ln_p, sse, node] = grid_then_golden([&](double lp) { return fit.best_k(lp).second; }, p_lo, p_step,
                                                  p_count, set.p_tolerance);
  (void)sse;
  const auto [ln_k, sse_k] = fit.best_k(ln_p);
  ThresholdFit r;
  r.law = {std::exp(ln_k), std::exp(ln_p)};
  r.h_fit = integrate_depth(m, rise, r.law, series.t, series.h[0], set.steps);
  r.rms = std::sqrt(sse_k / double(series.t.size() - 1));
  r.h_max = static_depth(m, r.law.p_th);
  // k is not determined when the top of its range fits as well: the data are quasi-static.
  const double sse_top = fit.sse(fit.k_lo() + (fit.k_count() - 1) * fit.k_step(), ln_p);
  r.k_at_bound = sse_top <= sse_k * (1.0 + 1e-3) + 1e-30;
  r.p_at_bound = node == 0 || node == p_count - 1;
  r.evaluations = fit.evaluations;
  return r;
}

namespace {

DepthBracket bracket(const std::string& source, ThresholdModel m, double p_th, double fdem_depth) {
  DepthBracket b;
  b.source = source;
  b.p_core = m.p_core, b.x_c = m.x_c, b.n = m.n;
  m.standoff = kStandoffModel;
  b.h_s3 = static_depth(m, p_th);
  m.standoff = kStandoffLab;
  b.h_s4 = static_depth(m, p_th);
  b.inside = fdem_depth >= std::min(b.h_s3, b.h_s4) && fdem_depth <= std::max(b.h_s3, b.h_s4);
  return b;
}

// The jet time factor of the table as a JetRise; the model covers a rising jet only.
JetRise rise_of(const coupling::TimeHistory& th, const fs::path& file, double t_end) {
  if (th.spike_factor > 0)
    throw common::ConfigError(cat(file.string(), ": /time: spike_factor ", g(th.spike_factor),
                                  ": the threshold model covers a monotone rise only (no water-hammer spike)"));
  if (th.t_stop < t_end)
    throw common::ConfigError(cat(file.string(), ": /time: t_stop ", g(th.t_stop), " s is inside the crater "
                                  "history (ends ", g(t_end), " s): the threshold model covers a rising jet only"));
  return {th.t_start, th.t_ramp, th.shape == coupling::RampShape::Smoothstep};
}

void onset_bounds(ThresholdCrossCheck& c) {
  const auto& s = c.series;
  const size_t first = size_t(std::find_if(s.h.begin(), s.h.end(), [](double h) { return h > 0; }) - s.h.begin());
  const double p0 = c.model.pressure(0.0);
  c.onset_p_hi = c.rise.factor(s.t[first]) * p0;
  c.onset_p_lo = first > 0 ? c.rise.factor(s.t[first - 1]) * p0 : 0.0;
  c.onset_h_lo = c.onset_p_hi > 0 ? static_depth(c.model, c.onset_p_hi) : 0.0;
  c.onset_h_hi = c.onset_p_lo > 0 ? static_depth(c.model, c.onset_p_lo) : std::numeric_limits<double>::infinity();
}

}  // namespace

ThresholdCrossCheck threshold_cross_check(const fs::path& run_dir, const FitSettings& settings) {
  const fs::path csv = run_dir / "fdem" / "crater.csv", h5 = run_dir / "coupling" / "boundary_table.h5";
  for (const auto& f : {csv, h5})
    if (!fs::exists(f))
      throw common::IoError(cat(f.string(), ": not found (expected a run directory runs/<case> holding coupling/ "
                                "and fdem/ of a completed run)"));
  ThresholdCrossCheck c;
  c.run_dir = run_dir;
  c.series = read_depth_series(csv);
  if (c.series.t.empty()) throw common::IoError(cat(csv.string(), ": no data rows"));
  const coupling::BoundaryTable table = coupling::read_boundary_table(h5);
  c.model = {table.fit.p_core, table.fit.x_c, table.fit.n, table.nozzle_height};
  validate(c.model, h5.string() + ": /fit");
  c.rise = rise_of(table.time, h5, c.series.t.back());
  c.fit = fit_rate_law(c.model, c.rise, c.series, settings);
  c.fdem_depth = c.series.h.back();
  c.physics = bracket("PHYSICS.md", {kPhysicsCore, kPhysicsCoreLength, kPhysicsExponent, 0.0}, c.fit.law.p_th,
                      c.fdem_depth);
  c.table = bracket("boundary table", c.model, c.fit.law.p_th, c.fdem_depth);
  onset_bounds(c);
  return c;
}

namespace {

std::string bracket_yaml(const DepthBracket& b) {
  return cat("{source: \"", b.source, "\", p_core_Pa: ", g(b.p_core), ", x_c_m: ", g(b.x_c), ", n: ", g(b.n),
             ", h_max_s3mm_m: ", g(b.h_s3), ", h_max_s4mm_m: ", g(b.h_s4), ", fdem_depth_inside: ",
             b.inside ? "true" : "false", "}");
}

}  // namespace

std::vector<std::vector<std::string>> threshold_summary(const ThresholdCrossCheck& c) {
  const auto mm = [](double v) { return fixed(v * 1e3, 3); };
  const auto range = [&](const DepthBracket& b) {
    return cat(mm(b.h_s4), " (S 4 mm) to ", mm(b.h_s3), " (S 3 mm); FDEM depth ", b.inside ? "inside" : "outside");
  };
  const ThresholdFit& f = c.fit;
  return {
      {"decay law of the table: p_core, x_c, n; standoff S",
       cat(fixed(c.model.p_core / 1e6, 1), " MPa, ", mm(c.model.x_c), " mm, ", fixed(c.model.n, 3), "; ",
           mm(c.model.standoff), " mm")},
      {"jet rise f(t)", cat(c.rise.smoothstep ? "smoothstep" : "linear", " 0 -> 1 over ", fixed(c.rise.t_ramp * 1e6, 2),
                            " us from ", fixed(c.rise.t_start * 1e6, 2), " us")},
      {"FDEM series: rows (nonzero depth), end time, final depth",
       cat(c.series.t.size(), " (", nonzero_depth_rows(c.series), "), ", fixed(c.series.t.back() * 1e6, 2), " us, ",
           mm(c.fdem_depth), " mm")},
      {"fitted p_th [MPa]", cat(fixed(f.law.p_th / 1e6, 2), f.p_at_bound ? " (at the end of its grid)" : "")},
      {"fitted k [m/s]", cat(g(f.law.k), f.k_at_bound ? " (not determined: the top of its range fits as well, the "
                                                        "depth follows the quasi-static law)" : "")},
      {"rms residual of h(t) [mm]", c.fdem_depth > 0 ? cat(fixed(f.rms * 1e3, 3), " (", fixed(100.0 * f.rms / c.fdem_depth, 1),
                                                              " % of the final depth)")
                                        : fixed(f.rms * 1e3, 3)},
      {"static h_max at p_th, table law, run standoff [mm]", mm(f.h_max)},
      {"bracket [mm], PHYSICS.md law (210 MPa, 6 mm, n 2)", range(c.physics)},
      {"bracket [mm], table law", range(c.table)},
      {"onset alone: p_th -> static h_max, table law, run S",
       cat(fixed(c.onset_p_lo / 1e6, 1), " to ", fixed(c.onset_p_hi / 1e6, 1), " MPa -> ", mm(c.onset_h_lo), " to ",
           mm(c.onset_h_hi), " mm")},
  };
}

std::string threshold_yaml(const ThresholdCrossCheck& c) {
  std::ostringstream os;
  os << "# Threshold-model cross-check (PHYSICS.md section 5, docs/validation.md): dh/dt = k (f(t) p(h) - p_th)+ / "
        "p_th\n# fitted to fdem/crater.csv, p(h) = p_core min(1, (x_c / (S + h))^n) from the boundary table; SI "
        "units.\n"
     << "run: \"" << c.run_dir.string() << "\"\n"
     << "standoff_m: " << g(c.model.standoff) << "\np_core_Pa: " << g(c.model.p_core) << "\nx_c_m: " << g(c.model.x_c)
     << "\nn: " << g(c.model.n) << "\nramp_start_s: " << g(c.rise.t_start) << "\nramp_s: " << g(c.rise.t_ramp)
     << "\nramp_shape: " << (c.rise.smoothstep ? "smoothstep" : "linear") << "\nrows: " << c.series.t.size()
     << "\nnonzero_depth_rows: " << nonzero_depth_rows(c.series) << "\np_th_Pa: " << g(c.fit.law.p_th)
     << "\nk_m_s: " << g(c.fit.law.k) << "\nrms_residual_m: " << g(c.fit.rms) << "\nh_max_m: " << g(c.fit.h_max)
     << "\nfdem_depth_m: " << g(c.fdem_depth) << "\nk_at_bound: " << (c.fit.k_at_bound ? "true" : "false")
     << "\np_th_at_bound: " << (c.fit.p_at_bound ? "true" : "false") << "\nevaluations: " << c.fit.evaluations
     << "\nbracket_physics: " << bracket_yaml(c.physics) << "\nbracket_table: " << bracket_yaml(c.table)
     << "\nonset_p_th_Pa: [" << g(c.onset_p_lo) << ", " << g(c.onset_p_hi) << "]\nonset_h_max_m: [" << g(c.onset_h_lo)
     << ", " << (std::isinf(c.onset_h_hi) ? std::string(".inf") : g(c.onset_h_hi)) << "]\n";
  os << "series_t_s: [";
  for (size_t i = 0; i < c.series.t.size(); ++i) os << (i ? ", " : "") << g(c.series.t[i]);
  os << "]\nseries_fdem_depth_m: [";
  for (size_t i = 0; i < c.series.h.size(); ++i) os << (i ? ", " : "") << g(c.series.h[i]);
  os << "]\nseries_model_depth_m: [";
  for (size_t i = 0; i < c.fit.h_fit.size(); ++i) os << (i ? ", " : "") << g(c.fit.h_fit[i]);
  os << "]\n";
  return os.str();
}

std::string threshold_csv_header() {
  return "run,standoff_m,p_core_Pa,x_c_m,n,ramp_s,p_th_Pa,k_m_s,rms_residual_m,h_max_m,fdem_depth_m,k_at_bound,"
         "physics_h_s3_m,physics_h_s4_m,physics_inside,table_h_s3_m,table_h_s4_m,table_inside,onset_p_th_lo_Pa,"
         "onset_p_th_hi_Pa\n";
}

std::string threshold_csv_row(const ThresholdCrossCheck& c) {
  return cat(c.run_dir.string(), ",", g(c.model.standoff), ",", g(c.model.p_core), ",", g(c.model.x_c), ",",
             g(c.model.n), ",", g(c.rise.t_ramp), ",", g(c.fit.law.p_th), ",", g(c.fit.law.k), ",", g(c.fit.rms), ",",
             g(c.fit.h_max), ",", g(c.fdem_depth), ",", int(c.fit.k_at_bound), ",", g(c.physics.h_s3), ",",
             g(c.physics.h_s4), ",", int(c.physics.inside), ",", g(c.table.h_s3), ",", g(c.table.h_s4), ",",
             int(c.table.inside), ",", g(c.onset_p_lo), ",", g(c.onset_p_hi), "\n");
}

}  // namespace jetgroove::pipelines
