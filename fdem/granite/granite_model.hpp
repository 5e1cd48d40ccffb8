// One call for the FDEM solver: from the `granite:` settings and the mesh's tet centroids and
// joint -> tet pairs, the per-tet and per-joint granite arrays (grains, materials, roles,
// flaws), the jet axis, and the realised statistics.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/granite/granite_settings.hpp"
#include "fdem/granite/jet_target.hpp"
#include "fdem/granite/joint_roles.hpp"
#include "fdem/granite/microstructure.hpp"

namespace jetgroove::fdem {

struct GraniteModel {
  Microstructure microstructure;
  std::vector<int32_t> tet_grain;  // [T] grain of each tet, -1 = Macro (centroid outside the region)
  TetMaterials tets;               // [T] mineral, rho, E, nu
  JointRowTable rows;              // property rows addressed by JointAssignment::row
  JointAssignment joints;          // [J] role, row, flaw flag
  DefectReport defects;
  JetTarget jet;
  std::vector<MineralStats> minerals;  // realised fractions (by tet volume) and grain sizes
};

// Centroids [3T] [m] and volumes [T] [m3] of tets given by node coordinates x [3N] [m] and
// connectivity tets [4T] (the inputs of build_granite_model, from the solver's arrays).
void tet_centroids_and_volumes(const std::vector<double>& x, const std::vector<int32_t>& tets,
                               std::vector<double>& centroids, std::vector<double>& volumes);

// tet_centroids: [3T] xyz per tet [m]; joint_tets: [2J] tet A, tet B per joint; tet_volume:
// [T] [m3] or empty (equal weights for the fractions).
GraniteModel build_granite_model(const GraniteSettings& settings, const std::vector<double>& tet_centroids,
                                 const std::vector<int32_t>& joint_tets, const std::vector<double>& tet_volume = {});

// JointProps of joint j: its row, penalties factor x the larger Young's modulus of its two tets
// (so the added compliance stays below 1/factor of either side).
JointProps granite_joint_props(const GraniteModel& m, const std::vector<int32_t>& joint_tets, int64_t j,
                               double normal_penalty_factor = kDefaultNormalPenaltyFactor,
                               double tangential_penalty_factor = kDefaultTangentialPenaltyFactor);

// Human-readable YAML summary (fractions, sizes, defects by role, jet axis) for logs and manifests.
std::string granite_summary(const GraniteModel& m, const GraniteSettings& settings);

}  // namespace jetgroove::fdem
