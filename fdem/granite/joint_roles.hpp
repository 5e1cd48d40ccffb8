// Joint roles and property rows of the granite model (intra-grain, grain boundary, same-mineral
// boundary, micro/macro interface, Macro), tetrahedron elastic properties, and the Defect
// Intensity algorithm that turns a seeded random fraction of microstructure joints into flaws.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "fdem/granite/material_library.hpp"

namespace jetgroove::fdem {

enum class JointRole : uint8_t {
  IntraGrain = 0,           // both tets in one grain: the mineral row
  GrainBoundary = 1,        // two grains of different minerals: the pair row (either order)
  SameMineralBoundary = 2,  // two grains of one mineral: MaterialLibrary::same_mineral decides
  Interface = 3,            // microstructure tet against a Macro tet: the Macro row
  Macro = 4,                // both tets Macro: the Macro row
};
constexpr int kJointRoleCount = 5;
const char* joint_role_name(JointRole role);
// Roles the defect algorithm may turn into flaws (the microstructure's joints).
inline bool is_microstructure_role(JointRole r) { return r <= JointRole::SameMineralBoundary; }

// Every joint row of a library, addressed by index. Layout: mineral m at m, its microcrack row
// at M + m; pair p at 2M + 2p, its microcrack at 2M + 2p + 1; Macro last.
struct JointRowTable {
  std::vector<JointRow> rows;
  std::vector<std::string> names;   // e.g. "quartz", "quartz (microcrack)", "quartz-feldspar", "macro"
  std::vector<int32_t> flaw_row;    // [rows] row of the same joint made a flaw, -1 if none (Macro)
  int32_t macro_row = -1;
};
JointRowTable build_joint_rows(const MaterialLibrary& lib);

// Per-joint result, arrays of length J.
struct JointAssignment {
  std::vector<uint8_t> role;  // [J] JointRole
  std::vector<int32_t> row;   // [J] index into JointRowTable::rows (the flaw row once a flaw)
  std::vector<uint8_t> flaw;  // [J] 1 if the defect algorithm made it a flaw
};

// tet_grain [T]: grain of each tet, -1 = Macro; grain_mineral [G]: mineral of each grain;
// joint_tets [2J]: tet A, tet B of each joint. Throws common::InternalError on bad indices.
JointAssignment assign_joint_roles(const MaterialLibrary& lib, const JointRowTable& table,
                                   const std::vector<int32_t>& tet_grain, const std::vector<int32_t>& grain_mineral,
                                   const std::vector<int32_t>& joint_tets);

// Elastic properties per tet: the grain's mineral row, Macro for tet_grain -1.
struct TetMaterials {
  std::vector<int32_t> mineral;        // [T] mineral index, -1 = Macro
  std::vector<double> density;         // [T] [kg/m3]
  std::vector<double> youngs_modulus;  // [T] [Pa]
  std::vector<double> poisson_ratio;   // [T] [-]
};
TetMaterials assign_tet_materials(const MaterialLibrary& lib, const std::vector<int32_t>& tet_grain,
                                  const std::vector<int32_t>& grain_mineral);

struct DefectRoleStats {
  int64_t joints = 0;     // microstructure joints of this role
  int64_t flaws = 0;      // of which flaws
  double fraction = 0.0;  // flaws / joints [-]
};
struct DefectReport {
  double requested = 0.0;  // DI asked for [-]
  double realised = 0.0;   // flaws / microstructure joints [-]
  int64_t joints = 0;      // microstructure joints (roles IntraGrain, GrainBoundary, SameMineralBoundary)
  int64_t flaws = 0;
  DefectRoleStats by_role[kJointRoleCount];
};

// Makes exactly round(di * N) of the N microstructure joints flaws, chosen uniformly at random
// by a seeded partial Fisher-Yates shuffle (so |realised - di| <= 1 / (2N)); their rows switch
// to the flaw rows. Joints already flaws are reset first, so a call is reproducible.
DefectReport assign_defects(double di, uint64_t seed, const JointRowTable& table, JointAssignment& joints);

}  // namespace jetgroove::fdem
