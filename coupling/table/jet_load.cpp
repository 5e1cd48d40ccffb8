// JetLoad: bilinear (r, s) lookup, time factor and jet-axis path of a boundary table.
#include "coupling/table/jet_load.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jetgroove::coupling {

namespace {

// 1 / spacing when the grid is uniform to rounding (1e-9 of a step), else 0.
double uniform_inverse_step(const std::vector<double>& g) {
  const double h = (g.back() - g.front()) / double(g.size() - 1);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (std::abs(g[i] - (g.front() + double(i) * h)) > 1e-9 * h) return 0.0;
  return 1.0 / h;
}

}  // namespace

JetLoad::JetLoad(BoundaryTable table)
    : table_(std::move(table)),
      r_inv_step_(uniform_inverse_step(table_.r)),
      s_inv_step_(uniform_inverse_step(table_.s)) {}

std::size_t JetLoad::cell(const std::vector<double>& gr, double inv_step, double v) {
  const std::size_t last = gr.size() - 2;
  std::size_t i;
  if (inv_step > 0) {
    const double x = (v - gr.front()) * inv_step;
    i = x <= 0 ? 0 : std::min(last, static_cast<std::size_t>(x));
    // The rounded index may be one off next to a node: step to the cell that holds v.
    if (i > 0 && v < gr[i]) --i;
    else if (i < last && v > gr[i + 1]) ++i;
    return i;
  }
  const auto it = std::upper_bound(gr.begin(), gr.end(), v);
  const std::size_t ub = static_cast<std::size_t>(it - gr.begin());
  return std::clamp<std::size_t>(ub == 0 ? 0 : ub - 1, 0, last);
}

JetLoad JetLoad::open(const std::filesystem::path& boundary_table_h5) {
  return JetLoad(read_boundary_table(boundary_table_h5));
}

JetLoad JetLoad::from_table(BoundaryTable table) {
  validate(table, "<memory>");
  return JetLoad(std::move(table));
}

std::array<double, 2> JetLoad::axis(double t) const {
  const JetPath& p = table_.path;
  const double tau = std::max(0.0, t - table_.time.t_start);
  switch (p.kind) {
    case PathKind::Fixed: return {p.x0, p.y0};
    case PathKind::Line: return {p.x0 + p.vx * tau, p.y0 + p.vy * tau};
    case PathKind::Arc: {
      const double phi = p.phase0 + p.omega * tau;
      return {p.centre_x + p.radius * std::cos(phi), p.centre_y + p.radius * std::sin(phi)};
    }
  }
  return {p.x0, p.y0};
}

namespace {

// Rise 0 -> 1 over t_ramp starting at x = 0 (a step when t_ramp = 0).
double rise(double x, double t_ramp, RampShape shape) {
  if (!(x > 0)) return 0.0;  // also catches x = -inf (t_stop = +inf)
  if (t_ramp <= 0 || x >= t_ramp) return 1.0;
  const double u = x / t_ramp;
  return shape == RampShape::Linear ? u : u * u * (3.0 - 2.0 * u);
}

}  // namespace

double JetLoad::ramp(double t) const {
  const TimeHistory& th = table_.time;
  double f = rise(t - th.t_start, th.t_ramp, th.shape) - rise(t - th.t_stop, th.t_ramp, th.shape);
  const double tau = t - th.t_start;
  if (th.spike_factor > 0 && tau >= 0 && tau < th.spike_duration)
    f = std::max(f, th.spike_factor * (1.0 - tau / th.spike_duration));
  return f;
}

std::array<double, 2> JetLoad::steady_interval() const {
  const TimeHistory& th = table_.time;
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (table_.path.kind != PathKind::Fixed) return {inf, inf};
  const double spike = th.spike_factor > 0 ? th.spike_duration : 0.0;
  return {th.t_start + std::max(th.t_ramp, spike), th.t_stop};
}

double JetLoad::grid_value(double r, double s) const {
  const std::vector<double>& rg = table_.r;
  const std::vector<double>& sg = table_.s;
  if (r > rg.back()) return 0.0;
  r = std::max(r, rg.front());
  s = std::clamp(s, sg.front(), sg.back());
  const std::size_t j = cell(rg, r_inv_step_, r);
  const std::size_t i = cell(sg, s_inv_step_, s);
  const double wr = (r - rg[j]) / (rg[j + 1] - rg[j]);
  const double ws = (s - sg[i]) / (sg[i + 1] - sg[i]);
  const std::size_t nr = rg.size();
  const double* lo = &table_.dp[i * nr + j];
  const double* hi = lo + nr;
  const double a = (1.0 - wr) * lo[0] + wr * lo[1];
  const double b = (1.0 - wr) * hi[0] + wr * hi[1];
  return (1.0 - ws) * a + ws * b;
}

double JetLoad::increment(double r, double s) const {
  const double s_max = table_.s.back();
  if (s <= s_max) return grid_value(r, s);
  const double q = s_max / s;
  const double n = table_.tail_exponent;
  return std::pow(q, n) * grid_value(r * std::pow(q, 0.5 * n), s_max);
}

double JetLoad::pressure_at(double x, double y, double z, const std::array<double, 2>& ax,
                            double f) const {
  const double dx = x - ax[0];
  const double dy = y - ax[1];
  const double r = std::sqrt(dx * dx + dy * dy);
  return table_.back_pressure + f * increment(r, table_.nozzle_height - z);
}

double JetLoad::pressure(double x, double y, double z, double t) const {
  return pressure_at(x, y, z, axis(t), ramp(t));
}

void JetLoad::pressure_batch(const double* xyz, std::size_t n, double t, double* p_out) const {
  const std::array<double, 2> ax = axis(t);
  const double f = ramp(t);
  for (std::size_t k = 0; k < n; ++k)
    p_out[k] = pressure_at(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2], ax, f);
}

}  // namespace jetgroove::coupling
