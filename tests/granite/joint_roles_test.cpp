// Joint roles and properties on a hand-built 3-grain mesh (issue 7, point 2): every joint's row
// matches the role its two tets' grains give, compared with the calibrated table's values.
#include "fdem/granite/joint_roles.hpp"

#include <gtest/gtest.h>

#include <map>

#include "common/error.hpp"
#include "common/files.hpp"
#include "kuhn_grid.hpp"

namespace jetgroove::fdem {
namespace {

const char* kFile = "cases/materials/sidobre.yaml";

// 6 x 2 x 3 cubes of 1 mm: x in [0,2) mm grain 0, [2,4) grain 1, [4,6) grain 2; z >= 2 mm Macro.
std::vector<int32_t> slab_grains(const test::KuhnGrid& g) {
  std::vector<int32_t> grain(g.tets());
  for (int32_t t = 0; t < g.tets(); ++t)
    grain[t] = g.centroid[3 * t + 2] >= 2e-3 ? -1 : static_cast<int32_t>(g.centroid[3 * t] / 2e-3);
  return grain;
}

struct Expected {
  JointRole role;
  double tensile_strength;  // [Pa] from PHYSICS.md section 4
  double cohesion;          // [Pa]
};

// The reference: role and (T, C) by the grains of the two tets, written out by hand.
Expected expected(int32_t ga, int32_t gb, const std::map<std::pair<int32_t, int32_t>, Expected>& table) {
  if (ga < 0 && gb < 0) return {JointRole::Macro, 8.9e6, 22.9e6};
  if (ga < 0 || gb < 0) return {JointRole::Interface, 8.9e6, 22.9e6};
  return table.at({std::min(ga, gb), std::max(ga, gb)});
}

void check_all_joints(const MaterialLibrary& lib, const std::vector<int32_t>& grain_mineral,
                      const std::map<std::pair<int32_t, int32_t>, Expected>& table, int roles_expected) {
  const test::KuhnGrid g = test::kuhn_grid(6, 2, 3, 1e-3);
  const std::vector<int32_t> tet_grain = slab_grains(g);
  const JointRowTable rows = build_joint_rows(lib);
  const JointAssignment a = assign_joint_roles(lib, rows, tet_grain, grain_mineral, g.joint_tets);
  ASSERT_EQ(a.role.size(), g.joint_tets.size() / 2);
  int seen[kJointRoleCount] = {};
  for (size_t j = 0; j < a.role.size(); ++j) {
    const Expected e = expected(tet_grain[g.joint_tets[2 * j]], tet_grain[g.joint_tets[2 * j + 1]], table);
    ASSERT_EQ(static_cast<JointRole>(a.role[j]), e.role) << "joint " << j;
    const JointRow& r = rows.rows[a.row[j]];
    ASSERT_NEAR(r.tensile_strength, e.tensile_strength, 1e-6) << "joint " << j << " " << rows.names[a.row[j]];
    ASSERT_NEAR(r.cohesion, e.cohesion, 1e-6) << "joint " << j << " " << rows.names[a.row[j]];
    EXPECT_EQ(a.flaw[j], 0);
    ++seen[a.role[j]];
  }
  int distinct = 0;
  for (int n : seen) distinct += n > 0;
  EXPECT_EQ(distinct, roles_expected);
  // Tets: the mineral's rho, E, nu; Macro above.
  const TetMaterials m = assign_tet_materials(lib, tet_grain, grain_mineral);
  for (int32_t t = 0; t < g.tets(); ++t) {
    const SolidRow& s = tet_grain[t] < 0 ? lib.macro_solid : lib.minerals[grain_mineral[tet_grain[t]]].solid;
    ASSERT_EQ(m.density[t], s.density);
    ASSERT_EQ(m.youngs_modulus[t], s.youngs_modulus);
    ASSERT_EQ(m.poisson_ratio[t], s.poisson_ratio);
  }
}

TEST(JointRoles, ThreeMineralsEveryJointMatchesItsRole) {
  const MaterialLibrary lib = load_material_library(kFile);
  const int32_t f = lib.mineral_index("feldspar"), q = lib.mineral_index("quartz"), b = lib.mineral_index("biotite");
  // grain 0 feldspar, 1 quartz, 2 biotite: intra rows, and pairs 0-1 and 1-2 (the slabs touch in order).
  const std::map<std::pair<int32_t, int32_t>, Expected> table = {
      {{0, 0}, {JointRole::IntraGrain, 16.88e6, 94.45e6}},
      {{1, 1}, {JointRole::IntraGrain, 18.70e6, 126.98e6}},
      {{2, 2}, {JointRole::IntraGrain, 17.56e6, 50.30e6}},
      {{0, 1}, {JointRole::GrainBoundary, 6.225e6, 77.50e6}},
      {{1, 2}, {JointRole::GrainBoundary, 12.69e6, 62.05e6}}};
  check_all_joints(lib, {f, q, b}, table, 4);
  // The feldspar-biotite pair, in the other order of grains (biotite first).
  const std::map<std::pair<int32_t, int32_t>, Expected> table2 = {
      {{0, 0}, {JointRole::IntraGrain, 17.56e6, 50.30e6}},
      {{1, 1}, {JointRole::IntraGrain, 16.88e6, 94.45e6}},
      {{2, 2}, {JointRole::IntraGrain, 18.70e6, 126.98e6}},
      {{0, 1}, {JointRole::GrainBoundary, 6.025e6, 50.66e6}},
      {{1, 2}, {JointRole::GrainBoundary, 6.225e6, 77.50e6}}};
  check_all_joints(lib, {b, f, q}, table2, 4);
}

TEST(JointRoles, SameMineralBoundaryTakesTheMineralRow) {
  const MaterialLibrary lib = load_material_library(kFile);
  const int32_t f = lib.mineral_index("feldspar"), q = lib.mineral_index("quartz");
  const std::map<std::pair<int32_t, int32_t>, Expected> table = {
      {{0, 0}, {JointRole::IntraGrain, 16.88e6, 94.45e6}},
      {{1, 1}, {JointRole::IntraGrain, 16.88e6, 94.45e6}},
      {{2, 2}, {JointRole::IntraGrain, 18.70e6, 126.98e6}},
      {{0, 1}, {JointRole::SameMineralBoundary, 16.88e6, 94.45e6}},
      {{1, 2}, {JointRole::GrainBoundary, 6.225e6, 77.50e6}}};
  check_all_joints(lib, {f, f, q}, table, 5);
}

TEST(JointRoles, SameMineralBoundaryTakesAnExplicitPairRow) {
  // pair_row: every [m, m] entry must be given; here with made-up values distinct from the table.
  std::string text = common::read_file(kFile);
  text.replace(text.find("mineral_row"), 11, "pair_row");
  const auto at = text.find("\nmacro:");
  std::string extra;
  for (const char* m : {"quartz", "feldspar", "biotite"})
    extra += std::string("  - minerals: [") + m + ", " + m + "]\n    joint: {tan_phi: 0.5, cohesion: 40 MPa, "
             "tensile_strength: 4 MPa, g_ic: 2 N/m, g_iic: 6 N/m}\n    microcrack: {tan_phi: 0.5, cohesion: 0.4 MPa, "
             "tensile_strength: 0.04 MPa, g_ic: 0.02 N/m, g_iic: 0.06 N/m}\n";
  text.insert(at + 1, extra);
  const MaterialLibrary lib = parse_material_library(text, "pair_row.yaml");
  const int32_t f = lib.mineral_index("feldspar"), q = lib.mineral_index("quartz");
  const std::map<std::pair<int32_t, int32_t>, Expected> table = {
      {{0, 0}, {JointRole::IntraGrain, 16.88e6, 94.45e6}},
      {{1, 1}, {JointRole::IntraGrain, 16.88e6, 94.45e6}},
      {{2, 2}, {JointRole::IntraGrain, 18.70e6, 126.98e6}},
      {{0, 1}, {JointRole::SameMineralBoundary, 4e6, 40e6}},
      {{1, 2}, {JointRole::GrainBoundary, 6.225e6, 77.50e6}}};
  check_all_joints(lib, {f, f, q}, table, 5);
}

TEST(JointRoles, RowTableNamesAndFlawRows) {
  const MaterialLibrary lib = load_material_library(kFile);
  const JointRowTable t = build_joint_rows(lib);
  ASSERT_EQ(t.rows.size(), 13u);  // 3 minerals x 2 + 3 pairs x 2 + Macro: the table's 13 rows
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.flaw_row[r] < 0) continue;
    EXPECT_EQ(t.names[t.flaw_row[r]], t.names[r] + " (microcrack)");
    EXPECT_LT(t.rows[t.flaw_row[r]].tensile_strength, t.rows[r].tensile_strength);
  }
  EXPECT_EQ(t.names[t.macro_row], "macro");
  EXPECT_EQ(t.flaw_row[t.macro_row], -1);
}

TEST(JointRoles, BadIndicesAreInternalErrors) {
  const MaterialLibrary lib = load_material_library(kFile);
  const JointRowTable t = build_joint_rows(lib);
  EXPECT_THROW(assign_joint_roles(lib, t, {0, 0}, {0}, {0, 2}), common::InternalError);
  EXPECT_THROW(assign_joint_roles(lib, t, {0, 1}, {0}, {0, 1}), common::InternalError);
  EXPECT_THROW(assign_joint_roles(lib, t, {0, 0}, {7}, {0, 1}), common::InternalError);
}

}  // namespace
}  // namespace jetgroove::fdem
