// Defect Intensity (issue 7, point 3): the realised flaw fraction is within 0.5 % of DI = 0.2,
// 0.25, 0.3, the choice is reproducible by seed, uniform over roles, and only touches
// microstructure joints, switching them to their microcrack rows.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

#include "fdem/granite/joint_roles.hpp"
#include "kuhn_grid.hpp"

namespace jetgroove::fdem {
namespace {

struct DefectRig {
  MaterialLibrary lib = load_material_library("cases/materials/sidobre.yaml");
  JointRowTable rows = build_joint_rows(lib);
  test::KuhnGrid grid = test::kuhn_grid(24, 12, 10, 1e-3);  // 17 280 tets, ~33 000 joints
  JointAssignment base;
  DefectRig() {
    // 2 mm slabs cycling feldspar, feldspar, quartz, biotite, ... in x; z >= 8 mm Macro.
    std::vector<int32_t> tet_grain(grid.tets()), grain_mineral;
    for (int g = 0; g < 12; ++g) grain_mineral.push_back(g % 4 == 3 ? 2 : (g % 4 == 2 ? 0 : 1));
    for (int32_t t = 0; t < grid.tets(); ++t)
      tet_grain[t] = grid.centroid[3 * t + 2] >= 8e-3 ? -1 : static_cast<int32_t>(grid.centroid[3 * t] / 2e-3);
    base = assign_joint_roles(lib, rows, tet_grain, grain_mineral, grid.joint_tets);
  }
};

TEST(Defects, RealisedFractionWithinHalfAPercent) {
  DefectRig s;
  for (const double di : {0.2, 0.25, 0.3}) {
    JointAssignment j = s.base;
    const DefectReport r = assign_defects(di, 42, s.rows, j);
    ASSERT_GT(r.joints, 20000);
    EXPECT_NEAR(r.realised, di, 0.005) << "DI " << di;  // acceptance
    EXPECT_LE(std::abs(r.realised - di), 0.5 / double(r.joints) + 1e-15) << "exact count round(DI N)";
    int64_t flaws = 0;
    for (size_t k = 0; k < j.flaw.size(); ++k) {
      flaws += j.flaw[k];
      const auto role = static_cast<JointRole>(j.role[k]);
      if (!is_microstructure_role(role)) {
        ASSERT_EQ(j.flaw[k], 0) << "Macro and interface joints are never flaws";
        ASSERT_EQ(j.row[k], s.base.row[k]);
      } else if (j.flaw[k]) {
        ASSERT_EQ(j.row[k], s.rows.flaw_row[s.base.row[k]]);
      } else {
        ASSERT_EQ(j.row[k], s.base.row[k]);
      }
    }
    EXPECT_EQ(flaws, r.flaws);
    RecordProperty("realised_" + std::to_string(di), std::to_string(r.realised));
  }
}

TEST(Defects, UniformOverRoles) {
  DefectRig s;
  JointAssignment j = s.base;
  const DefectReport r = assign_defects(0.3, 7, s.rows, j);
  for (int role = 0; role < kJointRoleCount; ++role) {
    const auto& st = r.by_role[role];
    if (!is_microstructure_role(static_cast<JointRole>(role))) {
      EXPECT_EQ(st.joints, 0);
      continue;
    }
    ASSERT_GT(st.joints, 500) << joint_role_name(static_cast<JointRole>(role));
    // A uniform choice gives each role a hypergeometric count: 5 standard deviations.
    const double sigma = std::sqrt(0.3 * 0.7 / double(st.joints));
    EXPECT_NEAR(st.fraction, 0.3, 5.0 * sigma) << joint_role_name(static_cast<JointRole>(role));
  }
}

TEST(Defects, ReproducibleBySeed) {
  DefectRig s;
  JointAssignment a = s.base, b = s.base, c = s.base;
  assign_defects(0.25, 123, s.rows, a);
  assign_defects(0.25, 123, s.rows, b);
  assign_defects(0.25, 124, s.rows, c);
  EXPECT_EQ(a.flaw, b.flaw);
  EXPECT_EQ(a.row, b.row);
  EXPECT_NE(a.flaw, c.flaw);
  // A second call on the same arrays starts from the unflawed rows: same result as a fresh one.
  assign_defects(0.25, 123, s.rows, c);
  EXPECT_EQ(a.flaw, c.flaw);
  EXPECT_EQ(a.row, c.row);
  const DefectReport none = assign_defects(0.0, 1, s.rows, c);
  EXPECT_EQ(none.flaws, 0);
  EXPECT_EQ(c.row, s.base.row);
}

TEST(Defects, RejectsOutOfRangeIntensity) {
  DefectRig s;
  JointAssignment j = s.base;
  EXPECT_THROW(assign_defects(1.5, 1, s.rows, j), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
