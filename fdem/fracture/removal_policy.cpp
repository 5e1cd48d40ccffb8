// Removal policy registry and removal bookkeeping (see removal_policy.hpp).
#include "fdem/fracture/removal_policy.hpp"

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

void select_removals(const RemovalSettings& s, const Fragments& fr, std::vector<int32_t>& rows) {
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
