// Crater metrics (see crater_metrics.hpp).
#include "fdem/fracture/crater_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Range of c . p over the cross-section of tet corners p[4] with the plane z = zs.
bool section_range(const double p[4][3], double zs, double tol, const double c[2], double& lo,
                   double& hi) {
  bool any = false;
  const auto take = [&](double x, double y) {
    const double v = c[0] * x + c[1] * y;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    any = true;
  };
  for (int k = 0; k < 4; ++k)
    if (std::abs(p[k][2] - zs) <= tol) take(p[k][0], p[k][1]);
  for (const auto& e : kEdges) {
    const double* a = p[e[0]];
    const double* b = p[e[1]];
    const double da = a[2] - zs, db = b[2] - zs;
    if ((da < -tol && db > tol) || (da > tol && db < -tol)) {
      const double t = da / (da - db);
      take(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
    }
  }
  return any;
}

}  // namespace

CraterMetrics crater_metrics(const CraterSettings& s, std::span<const int32_t> tet_nodes,
                             std::span<const double> x0, std::span<const uint8_t> removed,
                             std::span<const double> tet_volume, std::span<const double> tet_mass) {
  const size_t nt = tet_nodes.size() / 4;
  if (removed.size() != nt || tet_volume.size() != nt || tet_mass.size() != nt)
    throw common::InternalError("crater_metrics: removed, tet_volume, tet_mass must hold T values");
  const double th = std::hypot(s.path_direction[0], s.path_direction[1]);
  if (!(th > 0.0))
    throw common::ConfigError("crater_metrics: path_direction needs a horizontal component");
  const double t[2] = {s.path_direction[0] / th, s.path_direction[1] / th};
  const double across[2] = {-t[1], t[0]};
  CraterMetrics m;
  const int32_t nb = std::max(s.profile_bins, 0);
  const double bw = nb > 0 ? (s.profile_end - s.profile_start) / nb : 0.0;
  m.profile_s.resize(nb);
  m.profile_depth.assign(nb, 0.0);
  for (int32_t b = 0; b < nb; ++b) m.profile_s[b] = s.profile_start + (b + 0.5) * bw;
  const double inf = std::numeric_limits<double>::infinity();
  double zmin = inf, lo = inf, hi = -inf;
  for (size_t e = 0; e < nt; ++e) {
    if (!removed[e]) continue;
    ++m.removed_tets;
    m.removed_volume += tet_volume[e];
    m.removed_mass += tet_mass[e];
    double p[4][3], smin = inf, smax = -inf, ztet = inf, size = 0.0;
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 3; ++k) p[c][k] = x0[3 * tet_nodes[4 * e + c] + k];
      ztet = std::min(ztet, p[c][2]);
      const double sc = (p[c][0] - s.path_origin[0]) * t[0] + (p[c][1] - s.path_origin[1]) * t[1];
      smin = std::min(smin, sc);
      smax = std::max(smax, sc);
      size = std::max(size, std::abs(p[c][2]) + std::abs(p[c][0]) + std::abs(p[c][1]));
    }
    zmin = std::min(zmin, ztet);
    section_range(p, s.surface_z, 1e-12 * size, across, lo, hi);
    const double dtet = std::max(0.0, s.surface_z - ztet);
    for (int32_t b = 0; b < nb && bw > 0.0; ++b) {
      const double b0 = s.profile_start + b * bw, b1 = b0 + bw;
      if (smax > b0 && smin < b1) m.profile_depth[b] = std::max(m.profile_depth[b], dtet);
    }
  }
  if (m.removed_tets > 0) m.max_depth = std::max(0.0, s.surface_z - zmin);
  if (hi >= lo) m.width = hi - lo;
  return m;
}

FragmentSizes fragment_sizes(const Fragments& fr) {
  FragmentSizes out;
  std::vector<const Fragment*> det;
  for (const Fragment& f : fr.fragments()) {
    ++out.count;
    if (!f.fixed) det.push_back(&f);
  }
  std::stable_sort(det.begin(), det.end(), [](const Fragment* a, const Fragment* b) {
    return a->volume > b->volume;
  });
  out.detached = static_cast<int32_t>(det.size());
  for (const Fragment* f : det) {
    out.volumes.push_back(f->volume);
    out.tets.push_back(f->tets);
  }
  return out;
}

int32_t BrokenJointCounts::by_role(int r) const {
  return std::accumulate(by_role_mode[r], by_role_mode[r] + 4, 0);
}

int32_t BrokenJointCounts::by_mode(int md) const {
  int32_t n = 0;
  for (int r = 0; r < kJointRoles; ++r) n += by_role_mode[r][md];
  return n;
}

BrokenJointCounts count_broken_joints(std::span<const uint8_t> broken,
                                      std::span<const uint8_t> role,
                                      std::span<const uint8_t> mode) {
  if (role.size() != broken.size() || (!mode.empty() && mode.size() != broken.size()))
    throw common::InternalError("count_broken_joints: role and mode must hold J values");
  BrokenJointCounts c;
  for (size_t j = 0; j < broken.size(); ++j) {
    if (!broken[j]) continue;
    if (role[j] >= kJointRoles || (!mode.empty() && mode[j] >= 4))
      throw common::ConfigError("count_broken_joints: joint " + std::to_string(j) + " has role " +
                                std::to_string(role[j]) + " (expected < 3) or mode above 3");
    ++c.total;
    ++c.by_role_mode[role[j]][mode.empty() ? 0 : mode[j]];
  }
  return c;
}

}  // namespace jetgroove::fdem
