// Fragment removal policies, a small explicit registry (isolated, exposed, free, mobile), and the
// bookkeeping of what removal takes out of the model (volume, mass, momentum, kinetic energy).
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fdem/fracture/fragments.hpp"
#include "fdem/fracture/wetted_surface.hpp"

namespace jetgroove::fdem {

enum class RemovalPolicy : uint8_t {
  Isolated = 0,  // every fragment not attached to the fixed body
  Exposed = 1,   // only detached fragments touching the wetted surface
  Free = 2,      // detached fragments stay as discrete bodies until they leave the crater
                 // region box or move more than max_displacement
  Mobile = 3,    // detached wetted fragments no longer held in their socket: at least
                 // min_free_fraction of their boundary area is wetted surface, void or open crack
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
  double min_free_fraction = 0.5;    // policy mobile: free share of the boundary area [-]
  // Policy mobile: a broken joint opened more than this holds nothing [m]; < 0 = automatic,
  // 1e-4 x the mean tet size (~3 x the penalty closure of a joint under 100 MPa, so a closed,
  // compressed crack never counts as open, while a crack pried open by water does).
  double open_aperture = -1.0;
};

// Reference area of every face of the table [NF] [m2] at positions x [3N] [m].
std::vector<double> surface_face_areas(const SurfaceFaces& s, std::span<const double> x);

// Policy mobile: the share [-] of each fragment's boundary area that does not hold it, per row
// of fr.fragments() (after summarize) into free_fraction. A boundary face of a fragment is free
// when it is a wetted external face, faces a removed tet (a void), or is a side of a broken
// joint opened more than open_aperture; it holds when it is a dry external face (confinement,
// constraint) or a closed broken joint (compression, friction). Intact joints and broken joints
// inside the fragment are not boundary. face_area [NF] [m2]; joint_intact [J]; removed [T];
// face_wetted [NF]; aperture [J] [m] (joint_apertures).
void fragment_free_fractions(const Fragments& fr, const SurfaceFaces& s,
                             std::span<const double> face_area, std::span<const uint8_t> joint_intact,
                             std::span<const uint8_t> removed, std::span<const uint8_t> face_wetted,
                             std::span<const double> aperture, double open_aperture,
                             std::vector<double>& free_fraction);

// Rows of fr.fragments() (after summarize with x, x0 for the free policy) to remove now, in
// increasing order. A fragment attached to the fixed body is never removed. free_fraction:
// per row (fragment_free_fractions), needed by the mobile policy only.
void select_removals(const RemovalSettings& s, const Fragments& fr, std::vector<int32_t>& rows,
                     std::span<const double> free_fraction = {});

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
