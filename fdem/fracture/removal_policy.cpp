// Removal policy registry and removal bookkeeping (see removal_policy.hpp).
#include "fdem/fracture/removal_policy.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

constexpr RemovalPolicyEntry kPolicies[] = {
    {"isolated", RemovalPolicy::Isolated, "every fragment not attached to the fixed body"},
    {"exposed", RemovalPolicy::Exposed,
     "only detached fragments touching the wetted surface (free to leave with the water)"},
    {"free", RemovalPolicy::Free,
     "detached fragments stay as discrete bodies, deleted once they leave the crater region "
     "box or exceed the displacement limit"},
    {"mobile", RemovalPolicy::Mobile,
     "detached wetted fragments no longer held: at least min_free_fraction of their boundary "
     "area is wetted surface, void or open crack (a fragment clamped in its pit stays)"},
};

bool outside(const RemovalSettings& s, const double c[3]) {
  for (int k = 0; k < 3; ++k)
    if (c[k] < s.region_min[k] || c[k] > s.region_max[k]) return true;
  return false;
}

}  // namespace

std::span<const RemovalPolicyEntry> removal_policies() { return kPolicies; }

RemovalPolicy removal_policy(std::string_view name) {
  std::string valid;
  for (const RemovalPolicyEntry& e : kPolicies) {
    if (e.name == name) return e.policy;
    if (!valid.empty()) valid += ", ";
    valid += e.name;
  }
  throw common::ConfigError("unknown fragment removal policy \"" + std::string(name) +
                            "\"; valid policies: " + valid);
}

std::string_view removal_policy_name(RemovalPolicy p) {
  for (const RemovalPolicyEntry& e : kPolicies)
    if (e.policy == p) return e.name;
  throw common::InternalError("removal_policy_name: policy not in the registry");
}

std::vector<double> surface_face_areas(const SurfaceFaces& s, std::span<const double> x) {
  std::vector<double> a(s.tet.size());
  for (size_t f = 0; f < a.size(); ++f) {
    const double* p[3] = {&x[3 * s.nodes[3 * f]], &x[3 * s.nodes[3 * f + 1]], &x[3 * s.nodes[3 * f + 2]]};
    const double e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    a[f] = 0.5 * std::sqrt(std::pow(e1[1] * e2[2] - e1[2] * e2[1], 2) + std::pow(e1[2] * e2[0] - e1[0] * e2[2], 2) +
                           std::pow(e1[0] * e2[1] - e1[1] * e2[0], 2));
  }
  return a;
}

void fragment_free_fractions(const Fragments& fr, const SurfaceFaces& s,
                             std::span<const double> face_area, std::span<const uint8_t> joint_intact,
                             std::span<const uint8_t> removed, std::span<const uint8_t> face_wetted,
                             std::span<const double> aperture, double open_aperture,
                             std::vector<double>& free_fraction) {
  const size_t nr = fr.fragments().size();
  std::vector<double> total(nr, 0.0);  // event time (a refresh), not per step
  free_fraction.assign(nr, 0.0);
  for (int32_t f = 0; f < s.count(); ++f) {
    const int32_t t = s.tet[f], r = fr.fragment_of(t);
    if (r < 0) continue;  // removed tet
    const int32_t j = s.joint[f];
    bool free = false;
    if (j < 0) {
      free = face_wetted[f] != 0;
    } else {
      const int32_t side = (f - s.n_boundary) % 2;
      const int32_t other = s.tet[s.joint_face(j, 1 - side)];
      if (removed[other]) free = true;
      else if (joint_intact[j] || fr.fragment_of(other) == r) continue;  // inside the fragment
      else free = aperture[j] > open_aperture;
    }
    total[r] += face_area[f];
    if (free) free_fraction[r] += face_area[f];
  }
  for (size_t r = 0; r < nr; ++r) free_fraction[r] = total[r] > 0.0 ? free_fraction[r] / total[r] : 0.0;
}

void select_removals(const RemovalSettings& s, const Fragments& fr, std::vector<int32_t>& rows,
                     std::span<const double> free_fraction) {
  if (s.policy == RemovalPolicy::Mobile && free_fraction.size() != fr.fragments().size())
    throw common::InternalError("select_removals: policy mobile needs a free fraction per fragment");
  rows.clear();
  const std::vector<Fragment>& f = fr.fragments();
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i].fixed) continue;
    bool take = false;
    switch (s.policy) {
      case RemovalPolicy::Isolated: take = true; break;
      case RemovalPolicy::Exposed: take = f[i].wetted; break;
      case RemovalPolicy::Free:
        take = outside(s, f[i].centroid) ||
               (s.max_displacement > 0.0 && f[i].max_displacement > s.max_displacement);
        break;
      case RemovalPolicy::Mobile: take = f[i].wetted && free_fraction[i] >= s.min_free_fraction; break;
    }
    if (take) rows.push_back(static_cast<int32_t>(i));
  }
}

void remove_fragments(const Fragments& fr, std::span<const int32_t> rows,
                      std::span<const int32_t> tet_nodes, std::span<const double> tet_volume,
                      std::span<const double> tet_mass, std::span<const double> v,
                      std::span<uint8_t> removed, std::vector<int32_t>& new_tets,
                      RemovedBooks& books) {
  const int32_t nt = static_cast<int32_t>(removed.size());
  std::vector<uint8_t> take_row(fr.fragments().size(), 0);  // event time, not per step
  for (int32_t r : rows) take_row.at(r) = 1;
  for (int32_t t = 0; t < nt; ++t) {
    const int32_t r = fr.fragment_of(t);
    if (r < 0 || !take_row[r] || removed[t]) continue;
    removed[t] = 1;
    new_tets.push_back(t);
    ++books.tets;
    books.volume += tet_volume[t];
    books.mass += tet_mass[t];
    for (int c = 0; c < 4; ++c) {
      const double* vn = &v[3 * tet_nodes[4 * t + c]];
      const double mq = 0.25 * tet_mass[t];
      for (int k = 0; k < 3; ++k) books.momentum[k] += mq * vn[k];
      books.kinetic_energy += 0.5 * mq * (vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]);
    }
  }
  books.fragments += static_cast<int32_t>(rows.size());
}

}  // namespace jetgroove::fdem
