// Fragment removal policies, a small explicit registry (isolated, exposed, free), and the
// bookkeeping of what removal takes out of the model (volume, mass, momentum, kinetic energy).
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fdem/fracture/fragments.hpp"

namespace jetgroove::fdem {

enum class RemovalPolicy : uint8_t {
  Isolated = 0,  // every fragment not attached to the fixed body
  Exposed = 1,   // only detached fragments touching the wetted surface
  Free = 2,      // detached fragments stay as discrete bodies until they leave the crater
                 // region box or move more than max_displacement
};

struct RemovalPolicyEntry {
  std::string_view name;
  RemovalPolicy policy;
  std::string_view doc;
};

// The registry: every policy with its name and one line of documentation.
std::span<const RemovalPolicyEntry> removal_policies();
// Policy by name; an unknown name throws ConfigError listing the valid ones.
RemovalPolicy removal_policy(std::string_view name);
std::string_view removal_policy_name(RemovalPolicy p);

struct RemovalSettings {
  RemovalPolicy policy = RemovalPolicy::Exposed;
  double region_min[3] = {0, 0, 0};  // crater region box (policy free) [m]
  double region_max[3] = {0, 0, 0};  // [m]
  double max_displacement = 0.0;     // policy free: remove beyond this, <= 0 = off [m]
};

// Rows of fr.fragments() (after summarize with x, x0 for the free policy) to remove now, in
// increasing order. A fragment attached to the fixed body is never removed.
void select_removals(const RemovalSettings& s, const Fragments& fr, std::vector<int32_t>& rows);

// What removal took out of the model, accumulated over the run.
struct RemovedBooks {
  int32_t fragments = 0, tets = 0;
  double volume = 0.0;                 // reference volume [m3]
  double mass = 0.0;                   // [kg]
  std::array<double, 3> momentum{};    // [kg m/s]
  double kinetic_energy = 0.0;         // [J]
};

// Marks every tet of the fragment rows as removed (removed: [T], set to 1), appends them to
// new_tets (increasing per fragment) and books them: tet_volume, tet_mass [T] [m3], [kg]
// (lumped: a quarter of the tet mass on each corner), v [3N] [m/s].
void remove_fragments(const Fragments& fr, std::span<const int32_t> rows,
                      std::span<const int32_t> tet_nodes, std::span<const double> tet_volume,
                      std::span<const double> tet_mass, std::span<const double> v,
                      std::span<uint8_t> removed, std::vector<int32_t>& new_tets,
                      RemovedBooks& books);

}  // namespace jetgroove::fdem
