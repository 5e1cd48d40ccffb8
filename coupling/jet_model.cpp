// JetModel: per-standoff fits -> peak and width laws -> sampled boundary table.
#include "coupling/jet_model.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::coupling {

using common::cat;

double JetModel::exponent(double s) const {
  if (exponent_fit.empty()) return 2.0;
  if (s <= s_fit.front()) return exponent_fit.front();
  if (s >= s_fit.back()) return exponent_fit.back();
  const std::size_t j = std::upper_bound(s_fit.begin(), s_fit.end(), s) - s_fit.begin();
  const double w = (s - s_fit[j - 1]) / (s_fit[j] - s_fit[j - 1]);
  return (1 - w) * exponent_fit[j - 1] + w * exponent_fit[j];
}

ShapeFit JetModel::at(double s) const {
  ShapeFit f;
  f.shape = shape;
  f.kind = kind;
  f.p0 = decay.p0(s);
  f.width = width.width(s);
  f.exponent = exponent(s);
  return f;
}

double JetModel::increment(double r, double s) const { return at(s).value(r); }

JetModel build_jet_model(const std::vector<double>& standoffs, const std::vector<ShapeFit>& fits,
                         double x_c_default, double n_default) {
  if (fits.empty() || fits.size() != standoffs.size())
    throw common::InternalError(cat("build_jet_model: ", standoffs.size(), " standoffs, ",
                                    fits.size(), " fits"));
  JetModel m;
  m.shape = fits.front().shape;
  m.kind = fits.front().kind;
  m.s_fit = standoffs;
  for (const ShapeFit& f : fits) {
    m.p0_fit.push_back(f.p0);
    m.width_fit.push_back(f.width);
    m.exponent_fit.push_back(f.exponent);
  }
  m.decay = fit_decay(standoffs, m.p0_fit, x_c_default, n_default);
  m.width = fit_width_law(standoffs, m.width_fit, m.decay);
  return m;
}

BoundaryTable build_table(const JetModel& model, const TableGrid& grid, double nozzle_height,
                          double back_pressure) {
  if (grid.nr < 2 || grid.ns < 2 || !(grid.depth_range > 0))
    throw common::ConfigError(cat("boundary table grid: need nr, ns >= 2 and depth_range > 0, "
                                  "got nr = ", grid.nr, ", ns = ", grid.ns, ", depth_range = ",
                                  grid.depth_range, " m"));
  BoundaryTable t;
  const double s_lo = std::min(nozzle_height, model.s_fit.front());
  const double s_hi = nozzle_height + grid.depth_range;
  for (int i = 0; i < grid.ns; ++i) t.s.push_back(s_lo + (s_hi - s_lo) * i / (grid.ns - 1));
  double r_max = grid.r_max;
  if (r_max <= 0)
    for (double s : t.s) r_max = std::max(r_max, 1.02 * model.at(s).support_radius(1e-6));
  for (int j = 0; j < grid.nr; ++j) t.r.push_back(r_max * j / (grid.nr - 1));
  t.dp.reserve(t.r.size() * t.s.size());
  for (double s : t.s) {
    const ShapeFit f = model.at(s);
    for (double r : t.r) t.dp.push_back(f.value(r));
  }
  t.back_pressure = back_pressure;
  t.nozzle_height = nozzle_height;
  t.tail_exponent = model.decay.n;
  FitRecord& fr = t.fit;
  fr.shape = model.shape;
  fr.standoff = model.s_fit;
  fr.exponent = model.exponent_fit;
  fr.p0 = model.p0_fit;
  fr.width = model.width_fit;
  fr.p_core = model.decay.p_core;
  fr.x_c = model.decay.x_c;
  fr.n = model.decay.n;
  fr.decay_defaults = !model.decay.x_c_fitted || !model.decay.n_fitted;
  return t;
}

}  // namespace jetgroove::coupling
