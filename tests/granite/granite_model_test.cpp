// The solver-facing assembly on a hand-built mesh through a microstructure region embedded in
// Macro: arrays agree with the pieces, interface joints lie exactly on the region boundary.
#include "fdem/granite/granite_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kuhn_grid.hpp"

namespace jetgroove::fdem {
namespace {

TEST(GraniteModel, AssemblesTheArraysForTheSolver) {
  GraniteSettings s;
  s.library = load_material_library("cases/materials/sidobre.yaml");
  s.material_file = "cases/materials/sidobre.yaml";
  // Mesh: 16 x 16 x 8 cubes of 0.5 mm over [0, 8] x [0, 8] x [0, 4] mm; microstructure region
  // [2, 6] x [2, 6] x [1, 4] mm (top face shared with the block's top), Macro around it.
  const test::KuhnGrid g = test::kuhn_grid(16, 16, 8, 0.5e-3);
  s.microstructure.region.lo = {2e-3, 2e-3, 1e-3};
  s.microstructure.region.hi = {6e-3, 6e-3, 4e-3};
  s.microstructure.seed = 9;
  s.microstructure.minerals = s.library.composition;
  s.defect_intensity = 0.3;
  s.defect_seed = 9;
  s.jet.mode = JetTargetMode::FeldsparCenter;
  const GraniteModel m = build_granite_model(s, g.centroid, g.joint_tets);
  ASSERT_EQ(m.tet_grain.size(), size_t(g.tets()));
  for (int32_t t = 0; t < g.tets(); ++t) {
    const bool inside = s.microstructure.region.contains(&g.centroid[3 * t]);
    ASSERT_EQ(m.tet_grain[t] >= 0, inside) << t;
    ASSERT_EQ(m.tets.mineral[t] >= 0, inside) << t;
  }
  for (size_t j = 0; j < m.joints.role.size(); ++j) {
    const bool a = m.tet_grain[g.joint_tets[2 * j]] >= 0, b = m.tet_grain[g.joint_tets[2 * j + 1]] >= 0;
    const auto role = static_cast<JointRole>(m.joints.role[j]);
    ASSERT_EQ(role == JointRole::Interface, a != b) << j;
    ASSERT_EQ(role == JointRole::Macro, !a && !b) << j;
    if (!is_microstructure_role(role)) {
      ASSERT_EQ(m.joints.row[j], m.rows.macro_row);
    }
  }
  EXPECT_NEAR(m.defects.realised, 0.3, 0.005);
  const double p[3] = {m.jet.x, m.jet.y, 4e-3 - 1e-9};
  EXPECT_EQ(m.microstructure.grain_mineral[m.microstructure.locate(p)], s.library.mineral_index("feldspar"));
  // Penalties from the stiffer side: an interface joint next to Macro (E 67.3 GPa) takes 10 x 67.3 GPa.
  for (size_t j = 0; j < m.joints.role.size(); ++j)
    if (static_cast<JointRole>(m.joints.role[j]) == JointRole::Interface) {
      EXPECT_DOUBLE_EQ(granite_joint_props(m, g.joint_tets, j).normal_penalty, 10.0 * 67.3e9);
      break;
    }
  const std::string summary = granite_summary(m, s);
  EXPECT_THAT(summary, ::testing::HasSubstr("same_mineral_boundary: {joints: "));
  EXPECT_THAT(summary, ::testing::HasSubstr("jet: {location: feldspar_center"));
}

TEST(GraniteModel, TetCentroidsAndVolumes) {
  // Unit right tet scaled by 2 mm: volume (2 mm)^3 / 6, centroid at the mean of the corners.
  const std::vector<double> x = {0, 0, 0, 2e-3, 0, 0, 0, 2e-3, 0, 0, 0, 2e-3};
  std::vector<double> c, v;
  tet_centroids_and_volumes(x, {0, 1, 2, 3}, c, v);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0], 8e-9 / 6.0, 1e-24);
  EXPECT_NEAR(c[0], 0.5e-3, 1e-18);
  EXPECT_NEAR(c[2], 0.5e-3, 1e-18);
}

}  // namespace
}  // namespace jetgroove::fdem
