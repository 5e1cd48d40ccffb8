// Jet-axis placement on the microstructure's top surface (see the header for the rules).
#include "fdem/granite/jet_target.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

struct TopGrid {
  double cx, cy, z, radius, step;  // [m]
  int n;                           // samples per side of the square around the disc
  GrainBox top;                    // the region (samples outside it do not count)
  double px(int i) const { return cx - radius + (i + 0.5) * step; }
  double py(int j) const { return cy - radius + (j + 0.5) * step; }
  bool in_disc(int i, int j) const {
    const double dx = px(i) - cx, dy = py(j) - cy, p[3] = {px(i), py(j), z};
    return dx * dx + dy * dy <= radius * radius && top.contains(p);
  }
  // The same grid over a disc twice as wide, or false once the disc covers the whole top face.
  bool widen() {
    const double half_diag = 0.5 * std::hypot(top.hi[0] - top.lo[0], top.hi[1] - top.lo[1]);
    if (radius >= half_diag) return false;
    radius = std::min(2.0 * radius, half_diag);
    const double h = std::max(step, radius / 500.0);  // at most ~1000^2 samples
    n = std::max(2, static_cast<int>(std::ceil(2.0 * radius / h)));
    step = 2.0 * radius / n;
    return true;
  }
};

TopGrid top_grid(const Microstructure& ms, const JetTargetSpec& spec, double min_mean_size) {
  const auto& r = ms.region;
  TopGrid g;
  g.cx = 0.5 * (r.lo[0] + r.hi[0]);
  g.cy = 0.5 * (r.lo[1] + r.hi[1]);
  // Just inside the top face, so the sample belongs to the microstructure.
  g.z = r.hi[2] - 1e-9 * (r.hi[2] - r.lo[2]);
  g.top = r;
  const double side = std::min(r.hi[0] - r.lo[0], r.hi[1] - r.lo[1]);
  g.radius = std::min(spec.search_radius > 0.0 ? spec.search_radius : 0.25 * side, 0.5 * side);
  g.step = spec.resolution > 0.0 ? spec.resolution : min_mean_size / 25.0;
  g.n = std::max(2, static_cast<int>(std::ceil(2.0 * g.radius / g.step)));
  g.step = 2.0 * g.radius / g.n;
  return g;
}

int mineral_named(const MaterialLibrary& lib, const char* name, JetTargetMode mode) {
  const int m = lib.mineral_index(name);
  if (m < 0)
    throw common::ConfigError(cat("granite.jet_target.location: ", jet_target_mode_name(mode), " needs a mineral \"",
                                  name, "\" but ", lib.file, " has none"));
  return m;
}

JetTarget grain_centre(const Microstructure& ms, const TopGrid& g, int mineral, JetTargetMode mode) {
  struct Acc { double area = 0, sx = 0, sy = 0; };
  std::map<int32_t, Acc> acc;  // ordered: deterministic tie-breaking by grain id
  const double da = g.step * g.step;
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      if (!g.in_disc(i, j)) continue;
      const double p[3] = {g.px(i), g.py(j), g.z};
      const int32_t grain = ms.locate(p);
      if (ms.grain_mineral[grain] != mineral) continue;
      auto& a = acc[grain];
      a.area += da;
      a.sx += p[0] * da;
      a.sy += p[1] * da;
    }
  if (acc.empty()) {
    TopGrid wider = g;
    if (wider.widen()) return grain_centre(ms, wider, mineral, mode);
    throw common::ConfigError(cat("granite.jet_target.location: ", jet_target_mode_name(mode),
                                  ": the top surface holds no grain of that mineral"));
  }
  auto best = acc.begin();
  for (auto it = acc.begin(); it != acc.end(); ++it)
    if (it->second.area > best->second.area) best = it;
  JetTarget t;
  t.grain = best->first;
  t.section_area = best->second.area;
  t.x = best->second.sx / best->second.area;
  t.y = best->second.sy / best->second.area;
  return t;
}

// Bisection along the segment a -> b whose ends lie in different grains: a point on the
// boundary to within 1e-12 of the segment length.
void bisect(const Microstructure& ms, double z, double ax, double ay, double bx, double by, double& x, double& y) {
  const double pa[3] = {ax, ay, z};
  const int32_t ga = ms.locate(pa);
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double p[3] = {ax + mid * (bx - ax), ay + mid * (by - ay), z};
    (ms.locate(p) == ga ? lo : hi) = mid;
  }
  x = ax + 0.5 * (lo + hi) * (bx - ax);
  y = ay + 0.5 * (lo + hi) * (by - ay);
}

JetTarget boundary_point(const Microstructure& ms, const TopGrid& g, int biotite, int quartz) {
  std::vector<int32_t> grain(static_cast<size_t>(g.n) * g.n);
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      const double p[3] = {g.px(i), g.py(j), g.z};
      grain[static_cast<size_t>(j) * g.n + i] = ms.locate(p);
    }
  auto mineral = [&](int i, int j) { return ms.grain_mineral[grain[static_cast<size_t>(j) * g.n + i]]; };
  double best_d2 = 1e300;
  JetTarget t;
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      if (mineral(i, j) != biotite || !g.in_disc(i, j)) continue;
      const int nb[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= g.n || q[1] >= g.n || !g.in_disc(q[0], q[1]) || mineral(q[0], q[1]) != quartz)
          continue;
        double x, y;
        bisect(ms, g.z, g.px(i), g.py(j), g.px(q[0]), g.py(q[1]), x, y);
        const double d2 = (x - g.cx) * (x - g.cx) + (y - g.cy) * (y - g.cy);
        if (d2 < best_d2) {
          best_d2 = d2;
          t.x = x;
          t.y = y;
          t.grain = grain[static_cast<size_t>(j) * g.n + i];
          t.other_grain = grain[static_cast<size_t>(q[1]) * g.n + q[0]];
        }
      }
    }
  if (t.grain < 0) {
    TopGrid wider = g;
    if (wider.widen()) return boundary_point(ms, wider, biotite, quartz);
    throw common::ConfigError("granite.jet_target.location: biotite_quartz_boundary: biotite and quartz do not meet "
                              "on the top surface");
  }
  return t;
}

// The smallest ring radius (in steps of g.step, up to the top face's diagonal) on which a
// sample of the top face lies in another grain than t.grain; -1 if none does.
double boundary_distance(const Microstructure& ms, const TopGrid& g, const JetTarget& t) {
  if (t.grain < 0) return -1.0;
  const double reach = std::hypot(g.top.hi[0] - g.top.lo[0], g.top.hi[1] - g.top.lo[1]);
  for (double r = g.step; r <= reach; r += g.step) {
    const int n = std::max(8, static_cast<int>(std::ceil(2.0 * std::numbers::pi * r / g.step)));
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      const double p[3] = {t.x + r * std::cos(a), t.y + r * std::sin(a), g.z};
      if (g.top.contains(p) && ms.locate(p) != t.grain) return r;
    }
  }
  return -1.0;
}

}  // namespace

const char* jet_target_mode_name(JetTargetMode m) {
  switch (m) {
    case JetTargetMode::FeldsparCenter: return "feldspar_center";
    case JetTargetMode::QuartzCenter: return "quartz_center";
    case JetTargetMode::BiotiteQuartzBoundary: return "biotite_quartz_boundary";
    case JetTargetMode::Explicit: return "explicit";
  }
  return "?";
}

JetTarget place_jet(const Microstructure& ms, const MaterialLibrary& lib, const JetTargetSpec& spec) {
  double min_mean = 1e300;
  for (int32_t g = 0; g < ms.grain_count(); ++g)
    min_mean = std::min(min_mean, std::cbrt(6.0 / 3.14159265358979323846 * ms.grain_target_volume[g]));
  const TopGrid g = top_grid(ms, spec, min_mean);
  JetTarget t;
  switch (spec.mode) {
    case JetTargetMode::Explicit: {
      t.x = spec.x;
      t.y = spec.y;
      const double p[3] = {t.x, t.y, g.z};
      t.grain = ms.region.contains(p) ? ms.locate(p) : -1;
      break;
    }
    case JetTargetMode::FeldsparCenter: t = grain_centre(ms, g, mineral_named(lib, "feldspar", spec.mode), spec.mode); break;
    case JetTargetMode::QuartzCenter: t = grain_centre(ms, g, mineral_named(lib, "quartz", spec.mode), spec.mode); break;
    case JetTargetMode::BiotiteQuartzBoundary:
      t = boundary_point(ms, g, mineral_named(lib, "biotite", spec.mode), mineral_named(lib, "quartz", spec.mode));
      break;
  }
  t.boundary_distance = boundary_distance(ms, g, t);
  common::log_info("granite") << "jet target " << jet_target_mode_name(spec.mode) << ": axis (" << t.x << ", " << t.y
                              << ") m, grain " << t.grain << ", nearest other grain on the surface at "
                              << t.boundary_distance << " m";
  return t;
}

}  // namespace jetgroove::fdem
