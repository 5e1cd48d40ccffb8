// Extraction of the wall pressure profile and the nozzle exit flow from raw surface files.
#include "cfd/extraction.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::cfd {
using common::cat;

namespace {

int need_column(const RawSurface& s, const std::string& name) {
  const int c = s.column(name);
  if (c < 0) throw common::IoError(cat("raw surface of ", s.field, ": no column '", name, "'"));
  return c;
}

}  // namespace

WallProfile wall_profile(const RawSurface& s, double rho, double pb, double wedge_angle_deg, double length_scale) {
  const int cy = need_column(s, "y"), cz = need_column(s, "z"), cp = static_cast<int>(s.columns.size()) - 1;
  const double stretch = 1.0 / std::cos(0.5 * wedge_angle_deg * M_PI / 180.0);
  std::vector<std::pair<double, double>> pts;
  for (const auto& row : s.rows) pts.emplace_back(std::hypot(row[cy], row[cz]) * stretch, rho * row[cp] + pb);
  std::sort(pts.begin(), pts.end());
  WallProfile w;
  const double tol = 1e-9 * length_scale;
  for (std::size_t i = 0; i < pts.size();) {
    std::size_t j = i;
    double sum = 0;
    for (; j < pts.size() && pts[j].first - pts[i].first <= tol; ++j) sum += pts[j].second;
    w.r.push_back(pts[i].first);
    w.p.push_back(sum / static_cast<double>(j - i));
    i = j;
  }
  if (w.r.size() >= 2 && w.r[0] > tol) {
    const double r1 = w.r[0] * w.r[0], r2 = w.r[1] * w.r[1];
    const double p0 = w.p[0] - (w.p[1] - w.p[0]) * r1 / (r2 - r1);
    w.r.insert(w.r.begin(), 0.0);
    w.p.insert(w.p.begin(), p0);
  }
  return w;
}

ExitFlow exit_flow(const RawSurface& u, const RawSurface& p, double rho, double radius, int n_rings) {
  const int cy = need_column(u, "y"), cz = need_column(u, "z"), cu = need_column(u, "U_x");
  const int py = need_column(p, "y"), pz = need_column(p, "z"), pc = static_cast<int>(p.columns.size()) - 1;
  std::vector<double> su(n_rings, 0), sp(n_rings, 0);
  std::vector<int> nu(n_rings, 0), np(n_rings, 0);
  // The plane also cuts the ambient around the nozzle body (r > a): those faces are skipped.
  auto ring = [&](double y, double z) {
    const double rr = std::hypot(y, z) / radius;
    return rr > 1.0 + 1e-9 ? -1 : std::min(static_cast<int>(rr * n_rings), n_rings - 1);
  };
  for (const auto& row : u.rows)
    if (const int k = ring(row[cy], row[cz]); k >= 0) su[k] += row[cu], ++nu[k];
  for (const auto& row : p.rows)
    if (const int k = ring(row[py], row[pz]); k >= 0) sp[k] += row[pc], ++np[k];
  ExitFlow f;
  double rho_u2 = 0, pressure = 0;
  for (int k = 0; k < n_rings; ++k) {
    if (nu[k] == 0 || np[k] == 0)
      throw common::IoError(cat("exit plane: no sampled face in bore ring ", k, " of ", n_rings,
                                " (sampling plane outside the bore?)"));
    const double ro = radius * (k + 1) / n_rings, ri = radius * k / n_rings;
    const double area = M_PI * (ro * ro - ri * ri), ux = su[k] / nu[k];
    f.mass_flow += rho * ux * area;
    rho_u2 += rho * ux * ux * area;
    pressure += rho * (sp[k] / np[k]) * area;
  }
  f.momentum_flux = rho_u2 + pressure;
  f.bulk_velocity = f.mass_flow / (rho * M_PI * radius * radius);
  f.momentum_velocity = rho_u2 / f.mass_flow;
  return f;
}

}  // namespace jetgroove::cfd
