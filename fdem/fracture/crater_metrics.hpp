// Crater metrics from the removed tetrahedra in the reference configuration: maximum depth
// below the original surface, removed volume and mass, width at the surface across the jet
// path, depth profile along the path; fragment sizes; broken joints by role and failure mode.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fdem/fracture/fragments.hpp"

namespace jetgroove::fdem {

struct CraterSettings {
  double surface_z = 0.0;                    // height of the original surface [m]
  std::array<double, 3> path_origin{};       // a point of the jet path [m]
  std::array<double, 3> path_direction{1, 0, 0};  // path direction (its horizontal part is used) [-]
  double profile_start = 0.0;                // path coordinate of the first bin edge [m]
  double profile_end = 0.0;                  // ... of the last bin edge [m]
  int32_t profile_bins = 0;                  // 0 = no profile
};

struct CraterMetrics {
  double max_depth = 0.0;       // surface_z minus the deepest removed reference point, >= 0 [m]
  double removed_volume = 0.0;  // [m3]
  double removed_mass = 0.0;    // [kg]
  int32_t removed_tets = 0;
  double width = 0.0;  // extent across the path of the removed tets' cross-section at surface_z [m]
  std::vector<double> profile_s;      // [bins] bin centres along the path [m]
  // [bins] deepest removed point of the tets whose path extent overlaps the bin (open
  // intervals: a tet touching a bin edge does not count) [m]
  std::vector<double> profile_depth;
};

// tet_nodes [4T]; x0 [3N] reference positions [m]; removed [T]; tet_volume [T] [m3];
// tet_mass [T] [kg].
CraterMetrics crater_metrics(const CraterSettings& s, std::span<const int32_t> tet_nodes,
                             std::span<const double> x0, std::span<const uint8_t> removed,
                             std::span<const double> tet_volume, std::span<const double> tet_mass);

struct FragmentSizes {
  int32_t count = 0;             // fragments (not removed)
  int32_t detached = 0;          // of which not attached to the fixed body
  std::vector<double> volumes;   // detached fragment volumes, decreasing [m3]
  std::vector<int32_t> tets;     // their tet counts (same order)
};
// From fr after summarize().
FragmentSizes fragment_sizes(const Fragments& fr);

// Joint roles of the crater books: 0 intra-grain, 1 grain boundary (either mineral pairing),
// 2 flaw (a DI-weakened microstructure joint), 3 macro (the homogeneous Macro block and the
// micro/macro interface).
constexpr int kJointRoles = 4;
constexpr std::string_view kJointRoleNames[kJointRoles] = {"intra_grain", "grain_boundary",
                                                           "flaw", "macro"};
// Failure mode columns, the bits of fdem::FailureMode: 0 none, 1 tensile, 2 shear, 3 mixed.
constexpr std::string_view kFailureModeNames[4] = {"none", "tensile", "shear", "mixed"};

struct BrokenJointCounts {
  int32_t total = 0;
  int32_t by_role_mode[kJointRoles][4] = {};  // [role][mode]
  int32_t by_role(int r) const;
  int32_t by_mode(int m) const;
};
// broken [J] 1 = broken; role [J] < kJointRoles; mode [J] < 4 (empty = none).
BrokenJointCounts count_broken_joints(std::span<const uint8_t> broken,
                                      std::span<const uint8_t> role,
                                      std::span<const uint8_t> mode);

}  // namespace jetgroove::fdem
