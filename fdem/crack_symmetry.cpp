// Damage-envelope symmetry about the jet axis: sector radii, harmonics, centroid, and the
// axisymmetrised reference field on the same joints.
#include "fdem/crack_symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <utility>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

void check_spec(const CrackSymmetrySpec& s) {
  if (s.sectors < 2)
    throw common::ConfigError(cat("crack symmetry: sectors must be >= 2, got ", s.sectors));
  if (!(s.envelope_fraction > 0.0 && s.envelope_fraction <= 1.0))
    throw common::ConfigError(cat("crack symmetry: envelope_fraction must be in (0, 1], got ",
                                  s.envelope_fraction));
  if (!(s.ring_width > 0.0) || !(s.layer_depth > 0.0))
    throw common::ConfigError(cat("crack symmetry: ring_width and layer_depth must be positive "
                                  "lengths [m], got ", s.ring_width, " and ", s.layer_depth));
}

// Radius of sector k holding `fraction` of the sector's damage (0 for an undamaged sector).
double envelope_radius(std::vector<std::pair<double, double>>& r_w, double fraction) {
  double total = 0.0;
  for (const auto& p : r_w) total += p.second;
  if (total <= 0.0) return 0.0;
  std::sort(r_w.begin(), r_w.end());
  double cum = 0.0;
  for (const auto& p : r_w) {
    cum += p.second;
    if (cum >= fraction * total) return p.first;
  }
  return r_w.back().first;
}

}  // namespace

SymmetryMeasures symmetry_measures(const std::vector<double>& xyz, const std::vector<double>& w,
                                   const CrackSymmetrySpec& spec) {
  SymmetryMeasures m;
  const double two_pi = 2.0 * std::numbers::pi;
  std::vector<std::vector<std::pair<double, double>>> sector(spec.sectors);
  std::array<std::complex<double>, 4> harm{};
  std::complex<double> centroid;
  for (std::size_t j = 0; j < w.size(); ++j) {
    if (w[j] <= 0.0) continue;
    const double dx = xyz[3 * j] - spec.axis[0], dy = xyz[3 * j + 1] - spec.axis[1];
    const double th = std::atan2(dy, dx);
    for (int k = 0; k < 4; ++k) harm[k] += w[j] * std::polar(1.0, k * th);
    centroid += w[j] * std::complex<double>(dx, dy);
    m.damage_sum += w[j];
    const double u = (th + std::numbers::pi) / two_pi;  // [0, 1]
    const int k = std::min(spec.sectors - 1, static_cast<int>(u * spec.sectors));
    sector[k].emplace_back(std::hypot(dx, dy), w[j]);
  }
  if (m.damage_sum <= 0.0) return m;
  m.centroid_offset = std::abs(centroid) / m.damage_sum;
  for (int k = 0; k < 4; ++k) m.harmonic[k] = std::abs(harm[k]) / m.damage_sum;
  double lo = 1e300, hi = -1e300, sum = 0.0, sum2 = 0.0;
  for (auto& sec : sector) {
    const double r = envelope_radius(sec, spec.envelope_fraction);
    m.sector_radius.push_back(r);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    sum += r;
    sum2 += r * r;
  }
  m.radius_mean = sum / spec.sectors;
  m.radius_spread = hi - lo;
  m.radius_rms = std::sqrt(std::max(0.0, sum2 / spec.sectors - m.radius_mean * m.radius_mean));
  return m;
}

std::vector<double> joint_centroids(const Topology& t) {
  std::vector<double> c(3 * static_cast<std::size_t>(t.joint_count()), 0.0);
  for (int32_t j = 0; j < t.joint_count(); ++j)
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 3; ++k) c[3 * j + k] += t.x0[3 * t.joint_nodes[6 * j + i] + k] / 6.0;
  return c;
}

CrackSymmetry crack_symmetry(const Topology& topo, const std::vector<double>& damage,
                             const CrackSymmetrySpec& spec) {
  check_spec(spec);
  if (damage.size() != static_cast<std::size_t>(topo.joint_count()))
    throw common::ConfigError(cat("crack symmetry: ", damage.size(), " damage values for ",
                                  topo.joint_count(), " joints"));
  CrackSymmetry out;
  const std::vector<double> c = joint_centroids(topo);
  // (ring, layer) bin of every joint; the bin mean of d is the axisymmetric projection.
  std::vector<std::pair<long, long>> bin(damage.size());
  std::map<std::pair<long, long>, std::pair<double, int>> mean;
  for (std::size_t j = 0; j < damage.size(); ++j) {
    out.damaged += damage[j] > 0.0;
    out.broken += damage[j] >= 1.0;
    const double r = std::hypot(c[3 * j] - spec.axis[0], c[3 * j + 1] - spec.axis[1]);
    bin[j] = {std::lround(std::floor(r / spec.ring_width)),
              std::lround(std::floor(-c[3 * j + 2] / spec.layer_depth))};
    auto& b = mean[bin[j]];
    b.first += damage[j];
    b.second += 1;
  }
  std::vector<double> sym(damage.size());
  for (std::size_t j = 0; j < damage.size(); ++j) {
    const auto& b = mean[bin[j]];
    sym[j] = b.first / b.second;
  }
  out.measured = symmetry_measures(c, damage, spec);
  out.axisymmetric = symmetry_measures(c, sym, spec);
  return out;
}

}  // namespace jetgroove::fdem
