// The threshold model of PHYSICS.md section 5 (the crater bottom at depth h sees the jet
// increment p(h) = p_core min(1, (x_c / (S + h))^n), erosion stops where p falls to p_th), its
// fit to an FDEM depth-time series, and the issue-11 cross-check of a run directory.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace jetgroove::pipelines {

// The decay law of the boundary table's fit record (coupling/table/boundary_table.hpp), seen
// from a crater bottom h below the original surface: effective standoff S + h.
struct ThresholdModel {
  double p_core = 0.0;    // [Pa] core increment above Pb
  double x_c = 0.0;       // [m] core length
  double n = 2.0;         // [-] decay exponent
  double standoff = 0.0;  // [m] S, nozzle exit to the original rock surface
  double pressure(double h) const;  // p(h) [Pa], h [m] >= 0
};

// Throws ConfigError("<where>: <field> ...") unless p_core, x_c, n > 0 and S >= 0 (finite).
void validate(const ThresholdModel& m, const std::string& where);

// Static depth [m] where p(h) = p_th: x_c (p_core / p_th)^(1/n) - S; 0 when p_th >= p(0).
// Throws ConfigError for p_th <= 0 (no finite depth).
double static_depth(const ThresholdModel& m, double p_th);

// The coupling's jet time factor f(t) for a rising jet: 0 before t_start, then 0 -> 1 over
// t_ramp (linear, or smoothstep 3u^2 - 2u^3 as coupling.time.ramp_shape allows), 1 after.
struct JetRise {
  double t_start = 0.0;  // [s]
  double t_ramp = 0.0;   // [s], 0 = step
  bool smoothstep = false;
  double factor(double t) const;  // [-]
};

// An FDEM crater history: times strictly increasing, depth >= 0.
struct DepthSeries {
  std::vector<double> t;  // [s] crater.csv time_s
  std::vector<double> h;  // [m] crater.csv max_depth_m
};

// Reads time_s and max_depth_m of fdem/crater.csv. Throws IoError naming the file and the
// missing column or the line that is not a number.
DepthSeries read_depth_series(const std::filesystem::path& crater_csv);

// Erosion law dh/dt = k (f(t) p(h) - p_th)+ / p_th.
struct RateLaw {
  double k = 0.0;     // [m/s] erosion rate at an overpressure of one p_th
  double p_th = 0.0;  // [Pa] rock threshold
};

// h at every entry of `times` (strictly increasing) from h(times[0]) = h0 [m]: classical RK4
// with at most (times.back() - times[0]) / steps per step, landing on every time, each step
// capped at the quasi-static depth (see threshold_model.cpp for why the cap is exact).
std::vector<double> integrate_depth(const ThresholdModel& m, const JetRise& rise, const RateLaw& law,
                                    const std::vector<double>& times, double h0, int steps);

// The deterministic search of fit_rate_law. p_th: a log grid from p(0) 10^-p_decades to p(0),
// then golden section on log p_th between the neighbours of the best node. k: for each p_th,
// a log grid over [10^-k_decades_below, 10^k_decades_above] x_c / span (span = series
// duration), then golden section on log k between the neighbours of the best node.
// A crater history that jumps between sample times makes the misfit a sawtooth in p_th (one
// tooth per sample the onset f(t) p(0) = p_th crosses, ~0.07 in ln p_th on the benchmark): the
// default p_th grid (ln spacing 0.038) puts about two nodes on each tooth.
struct FitSettings {
  int p_points_per_decade = 60;
  double p_decades = 3.0;
  double p_tolerance = 1e-5;  // [-] final bracket width in ln p_th
  int k_points_per_decade = 2;
  double k_decades_below = 3.0, k_decades_above = 5.0;
  double k_tolerance = 1e-6;  // [-] final bracket width in ln k
  int steps = 1000;           // integration steps over the series span
};

struct ThresholdFit {
  RateLaw law;               // fitted k [m/s], p_th [Pa]
  double rms = 0.0;          // [m] residual over the rows after the first (the initial condition)
  double h_max = 0.0;        // [m] static depth at the fitted p_th
  std::vector<double> h_fit;  // [m] model depth at every series time
  bool k_at_bound = false;    // k at the top of its range: the rise is not rate-limited (k not determined)
  bool p_at_bound = false;    // p_th at an end of its grid
  int evaluations = 0;        // integrations made
};

// Least squares on h(t_i), the quantity FDEM measures, from h(t_0) = the first row. Why the
// search: both parameters are positive scales spanning decades, so both are searched in log; a
// grid first because the misfit need not be unimodal (a jumping history makes it a sawtooth in
// p_th), golden section after it for the resolution; a fixed step count (not an adaptive
// integrator) keeps the misfit a smooth, deterministic function of (k, p_th). A history that
// jumps to a bound (the fracturable zone's floor) cannot follow a law whose static depth keeps
// rising with f(t): the fit is then poor, which `rms` states; it is reported, never hidden.
// Throws ConfigError for an empty series, times not strictly
// increasing, negative or non-finite values, a bad model or rise; NumericsError when fewer than
// 3 rows have a nonzero depth (p_th is then not determined).
ThresholdFit fit_rate_law(const ThresholdModel& m, const JetRise& rise, const DepthSeries& series,
                          const FitSettings& settings = {});

// h_max for S = 3 mm and 4 mm at one p_th (PHYSICS.md's standoff range: model / experiments).
struct DepthBracket {
  std::string source;              // "PHYSICS.md" or "boundary table"
  double p_core = 0.0, x_c = 0.0, n = 0.0;  // [Pa], [m], [-]
  double h_s3 = 0.0, h_s4 = 0.0;  // [m]
  bool inside = false;             // the FDEM final depth lies in [h_s4, h_s3]
};

// The cross-check of one run directory (runs/<case> holding coupling/ and fdem/).
struct ThresholdCrossCheck {
  std::filesystem::path run_dir;
  ThresholdModel model;  // the run's table fit and standoff (nozzle_height)
  JetRise rise;
  DepthSeries series;
  ThresholdFit fit;
  double fdem_depth = 0.0;  // [m] last row of crater.csv
  DepthBracket physics, table;
  // The onset alone, independent of where the depth stops: the first nonzero depth at t_1 needs
  // p_th < f(t_1) p(0); zero depth at the row before, t_0, gives p_th >= f(t_0) p(0) in the
  // quasi-static limit (a slow rate could hide below one element). h_max at both, table law.
  double onset_p_lo = 0.0, onset_p_hi = 0.0;  // [Pa]
  double onset_h_lo = 0.0, onset_h_hi = 0.0;  // [m] h_max at onset_p_hi, onset_p_lo
};

// Reads RUN/fdem/crater.csv and RUN/coupling/boundary_table.h5 (IoError naming a missing or
// bad file; ConfigError for a jet that stops or spikes within the series), fits and brackets.
ThresholdCrossCheck threshold_cross_check(const std::filesystem::path& run_dir, const FitSettings& settings = {});

// Rows of the series with a nonzero depth (the report needs 3 to show the cross-check).
int nonzero_depth_rows(const DepthSeries& s);

// Quantity / value rows (mm, MPa, us) of the cross-check, for the report and the CLI.
std::vector<std::vector<std::string>> threshold_summary(const ThresholdCrossCheck& c);

std::string threshold_yaml(const ThresholdCrossCheck& c);  // RUN/fdem/threshold.yaml
std::string threshold_csv_header();
std::string threshold_csv_row(const ThresholdCrossCheck& c);

}  // namespace jetgroove::pipelines
