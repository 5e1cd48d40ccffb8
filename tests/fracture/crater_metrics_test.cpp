// A pre-cut cube in a block: removed by each policy as specified, and the crater metrics
// (depth, volume, mass, width, profile) equal the cube's geometry; broken-joint counts.
#include "fdem/fracture/crater_metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "block_mesh.hpp"
#include "fdem/fracture/fragments.hpp"
#include "fdem/fracture/removal_policy.hpp"
#include "fdem/fracture/wetted_surface.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 0.01;       // cube edge of the block mesh [m]
constexpr double kRho = 2650.0;   // [kg/m3]

// 4 x 4 x 4 block; the pre-cut cube is cells x, y in {1, 2} and layers z0, z0 + 1 (edge 2h).
struct PreCut {
  testing::BlockMesh m = testing::make_block_mesh(4, 4, 4, kH);
  std::vector<uint8_t> intact, fixed, in_cube;
  std::vector<double> mass;
  explicit PreCut(int z0) {
    in_cube.resize(m.n_tets());
    for (int32_t t = 0; t < m.n_tets(); ++t) {
      const auto c = m.cell_of(t);
      in_cube[t] = c[0] >= 1 && c[0] <= 2 && c[1] >= 1 && c[1] <= 2 && c[2] >= z0 && c[2] <= z0 + 1;
      mass.push_back(kRho * m.tet_volume[t]);
    }
    intact.resize(m.n_joints());
    for (int32_t j = 0; j < m.n_joints(); ++j)
      intact[j] = in_cube[m.joint_tets[2 * j]] == in_cube[m.joint_tets[2 * j + 1]];
    fixed.resize(m.n_nodes());
    for (int32_t i = 0; i < m.n_nodes(); ++i) fixed[i] = m.x0[3 * i + 2] < -4 * kH + 1e-12;
  }
  std::vector<int32_t> broken() const {
    std::vector<int32_t> b;
    for (int32_t j = 0; j < m.n_joints(); ++j)
      if (!intact[j]) b.push_back(j);
    return b;
  }
};

// Runs one removal pass with the given policy; returns the removed flags.
std::vector<uint8_t> remove_with(PreCut& pc, const RemovalSettings& s, WettedSurface& w,
                                 const std::vector<double>& x, RemovedBooks& books) {
  Fragments fr(pc.m.tet_nodes, pc.m.n_nodes(), pc.m.joint_tets);
  fr.refresh(pc.intact, {});
  std::vector<uint8_t> wet_tets, removed(pc.m.n_tets(), 0);
  w.wetted_tets(wet_tets);
  fr.summarize(pc.m.tet_volume, pc.fixed, wet_tets, x, pc.m.x0);
  EXPECT_EQ(fr.count(), 2);
  std::vector<int32_t> rows, gone;
  select_removals(s, fr, rows);
  const std::vector<double> v(x.size(), 0.0);
  remove_fragments(fr, rows, pc.m.tet_nodes, pc.m.tet_volume, pc.mass, v, removed, gone, books);
  w.update({}, gone, {});
  return removed;
}

WettedSurface wetted_top(const PreCut& pc) {
  WettedSurface w(build_surface_faces(pc.m.face_nodes, pc.m.face_tet, pc.m.joint_nodes,
                                      pc.m.joint_tets, pc.m.node_origin),
                  pc.m.n_tets(), 0.0);
  w.seed(testing::faces_at_z(pc.m, 0.0, 1e-12));
  w.update(pc.broken(), {}, {});
  return w;
}

TEST(CraterMetrics, PreCutCubeRemovedByEachPolicyWithExactGeometry) {
  for (const char* name : {"isolated", "exposed"}) {
    PreCut pc(0);
    WettedSurface w = wetted_top(pc);
    RemovalSettings s;
    s.policy = removal_policy(name);
    RemovedBooks books;
    const std::vector<uint8_t> removed = remove_with(pc, s, w, pc.m.x0, books);
    EXPECT_EQ(removed, pc.in_cube) << name;
    CraterSettings cs;
    cs.profile_start = 0.0;
    cs.profile_end = 4 * kH;
    cs.profile_bins = 4;
    const CraterMetrics cm =
        crater_metrics(cs, pc.m.tet_nodes, pc.m.x0, removed, pc.m.tet_volume, pc.mass);
    const double vol = 8 * kH * kH * kH;
    EXPECT_EQ(cm.removed_tets, 48);
    EXPECT_DOUBLE_EQ(cm.max_depth, 2 * kH);
    EXPECT_NEAR(cm.removed_volume, vol, 1e-12 * vol);  // sum of 48 tets: round-off only
    EXPECT_NEAR(cm.removed_mass, kRho * vol, 1e-12 * kRho * vol);
    EXPECT_NEAR(books.volume, vol, 1e-12 * vol);
    EXPECT_NEAR(cm.width, 2 * kH, 1e-15);
    EXPECT_EQ(cm.profile_depth, (std::vector<double>{0.0, 2 * kH, 2 * kH, 0.0}));
    // The crater walls and floor the cube uncovered are wetted now: 4 walls x 8 + floor 8 triangles.
    std::vector<int32_t> act;
    w.active_wetted_faces(act);
    int walls = 0;
    for (int32_t f : act) walls += w.faces().joint[f] >= 0;
    EXPECT_EQ(walls, 40) << name;
  }
}

TEST(CraterMetrics, BuriedCubeOnlyIsolatedRemovesIt) {
  for (const char* name : {"isolated", "exposed"}) {
    PreCut pc(1);
    WettedSurface w = wetted_top(pc);
    RemovalSettings s;
    s.policy = removal_policy(name);
    RemovedBooks books;
    const std::vector<uint8_t> removed = remove_with(pc, s, w, pc.m.x0, books);
    const bool isolated = std::string(name) == "isolated";
    EXPECT_EQ(removed == pc.in_cube, isolated) << name;
    EXPECT_EQ(books.tets, isolated ? 48 : 0);
    std::vector<int32_t> act;
    w.active_wetted_faces(act);
    EXPECT_EQ(act.size(), 32u) << "only the top faces: the buried crack is not connected";
  }
}

TEST(CraterMetrics, FreePolicyWaitsUntilTheFragmentMoves) {
  PreCut pc(0);
  WettedSurface w = wetted_top(pc);
  RemovalSettings s;
  s.policy = RemovalPolicy::Free;
  for (int k = 0; k < 3; ++k) {
    s.region_min[k] = -1.0;
    s.region_max[k] = 1.0;
  }
  s.max_displacement = 1e-3;
  RemovedBooks books;
  EXPECT_EQ(remove_with(pc, s, w, pc.m.x0, books), std::vector<uint8_t>(pc.m.n_tets(), 0));
  std::vector<double> x = pc.m.x0;
  for (int32_t t = 0; t < pc.m.n_tets(); ++t)
    if (pc.in_cube[t])
      for (int c = 0; c < 4; ++c) x[3 * pc.m.tet_nodes[4 * t + c] + 2] += 2e-3;  // lifted out
  EXPECT_EQ(remove_with(pc, s, w, x, books), pc.in_cube);
}

TEST(CraterMetrics, BrokenJointsByRoleAndMode) {
  const std::vector<uint8_t> broken = {1, 1, 0, 1, 1, 1};
  const std::vector<uint8_t> role = {0, 1, 1, 2, 1, 0};
  const std::vector<uint8_t> mode = {1, 2, 1, 3, 2, 1};
  const BrokenJointCounts c = count_broken_joints(broken, role, mode);
  EXPECT_EQ(c.total, 5);
  EXPECT_EQ(c.by_role(0), 2);
  EXPECT_EQ(c.by_role(1), 2);
  EXPECT_EQ(c.by_role(2), 1);
  EXPECT_EQ(c.by_mode(1), 2);
  EXPECT_EQ(c.by_mode(2), 2);
  EXPECT_EQ(c.by_mode(3), 1);
  EXPECT_EQ(c.by_role_mode[1][2], 2);
}

}  // namespace
}  // namespace jetgroove::fdem
