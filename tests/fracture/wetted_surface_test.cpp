// Wetted surface: on a hand-built face graph (a crack not connected stays dry, a crack opening
// into the surface is wetted within one update, closing faces stay wetted, removals flood
// their voids) and on a block mesh (incremental updates equal a full rebuild; a closed wetted
// cavity under uniform pressure carries no net force; the flaw-network reach follows only the
// listed joints).
#include "fdem/fracture/wetted_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "block_mesh.hpp"
#include "common/error.hpp"

namespace jetgroove::fdem {
namespace {

// Reference-mesh triangles: top face T0 = (0,1,2); joints J0 = (1,2,3) (edge 1-2 with T0),
// J2 = (2,3,4) (edges with J0 and J1), J1 = (3,4,5), J3 = (6,7,8) (touches nothing).
// Tets: 0 {T0, J0-A}, 1 {J0-B, J2-A}, 2 {J2-B, J1-A}, 3 {J1-B}, 4 {J3-A}, 5 {J3-B}.
struct Graph {
  std::vector<int32_t> origin, face_nodes, face_tet, joint_nodes, joint_tets;
  int32_t node(int32_t o) {
    origin.push_back(o);
    return static_cast<int32_t>(origin.size() - 1);
  }
  void joint(std::array<int32_t, 3> tri, int32_t ta, int32_t tb) {
    std::array<int32_t, 3> a, b;
    for (int i = 0; i < 3; ++i) a[i] = node(tri[i]);
    for (int i = 0; i < 3; ++i) b[i] = node(tri[i]);
    joint_nodes.insert(joint_nodes.end(), a.begin(), a.end());
    joint_nodes.insert(joint_nodes.end(), b.begin(), b.end());
    joint_tets.insert(joint_tets.end(), {ta, tb});
  }
  Graph() {
    for (int32_t o : {0, 1, 2}) face_nodes.push_back(node(o));
    face_tet.push_back(0);
    joint({1, 2, 3}, 0, 1);  // J0
    joint({3, 4, 5}, 2, 3);  // J1
    joint({2, 3, 4}, 1, 2);  // J2
    joint({6, 7, 8}, 4, 5);  // J3
  }
  SurfaceFaces faces() const {
    return build_surface_faces(face_nodes, face_tet, joint_nodes, joint_tets, origin);
  }
};

// Wetted flags: [T0, J0A, J0B, J1A, J1B, J2A, J2B, J3A, J3B].
std::vector<int> flags(const WettedSurface& w) {
  return std::vector<int>(w.wetted().begin(), w.wetted().end());
}

TEST(WettedSurface, HandBuiltGraphAdjacency) {
  const SurfaceFaces s = Graph().faces();
  ASSERT_EQ(s.count(), 9);
  const auto nb = [&](int32_t f) {
    return std::vector<int32_t>(s.adj.begin() + s.adj_off[f], s.adj.begin() + s.adj_off[f + 1]);
  };
  EXPECT_EQ(nb(0), (std::vector<int32_t>{1, 2}));           // T0 - J0 over edge 1-2
  EXPECT_EQ(nb(3), (std::vector<int32_t>{4, 5, 6}));        // J1 - J2 over edge 3-4
  EXPECT_EQ(nb(7), (std::vector<int32_t>{8}));              // J3 only with its twin
}

TEST(WettedSurface, DisconnectedCrackStaysDryConnectedOneIsWettedAtOnce) {
  WettedSurface w(Graph().faces(), 6, 0.0);
  w.seed(std::vector<int32_t>{0});
  EXPECT_EQ(w.update(std::vector<int32_t>{1, 3}, {}, {}), 0);  // J1 and J3 break: no path
  EXPECT_EQ(flags(w), (std::vector<int>{1, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(w.update(std::vector<int32_t>{0}, {}, {}), 2);  // J0 opens into the surface
  EXPECT_EQ(flags(w), (std::vector<int>{1, 1, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(w.update(std::vector<int32_t>{2}, {}, {}), 4);  // J2 links J1 to the water
  EXPECT_EQ(flags(w), (std::vector<int>{1, 1, 1, 1, 1, 1, 1, 0, 0}));
  std::vector<int32_t> act;
  w.active_wetted_faces(act);
  EXPECT_EQ(act, (std::vector<int32_t>{0, 1, 2, 3, 4, 5, 6}));  // J3 never gets pressure
}

TEST(WettedSurface, ApertureThresholdAndClosingFacesStayWetted) {
  WettedSurface w(Graph().faces(), 6, 1e-4);
  w.seed(std::vector<int32_t>{0});
  std::vector<double> ap(4, 0.0);
  EXPECT_EQ(w.update(std::vector<int32_t>{0}, {}, ap), 0);  // broken but closed
  ap[0] = 2e-4;
  EXPECT_EQ(w.update({}, {}, ap), 2);  // opens: wetted without a new event
  ap[0] = 0.0;
  EXPECT_EQ(w.update({}, {}, ap), 0);  // closes again
  EXPECT_EQ(flags(w), (std::vector<int>{1, 1, 1, 0, 0, 0, 0, 0, 0}));
}

TEST(WettedSurface, RemovalFloodsOnlyWettedVoids) {
  WettedSurface w(Graph().faces(), 6, 0.0);
  w.seed(std::vector<int32_t>{0});
  // Tet 3 (behind intact J1, dry) removed: J1-A is uncovered but not connected.
  EXPECT_EQ(w.update({}, std::vector<int32_t>{3}, {}), 0);
  // Tet 0 carried the top face: its void floods and wets the face it uncovered (J0-B).
  EXPECT_EQ(w.update({}, std::vector<int32_t>{0}, {}), 1);
  EXPECT_EQ(flags(w), (std::vector<int>{1, 0, 1, 0, 0, 0, 0, 0, 0}));
  std::vector<int32_t> act;
  w.active_wetted_faces(act);
  EXPECT_EQ(act, (std::vector<int32_t>{2}));  // T0 left with tet 0
  // J2 breaks: the water reaches it, then the uncovered J1-A, then floods tet 3's void.
  EXPECT_EQ(w.update(std::vector<int32_t>{2}, {}, {}), 3);
  EXPECT_EQ(flags(w), (std::vector<int>{1, 0, 1, 1, 0, 1, 1, 0, 0}));
}

TEST(WettedSurface, FillingCrackIsWettedWhenFullThenTheWaterGoesOn) {
  WettedSurface w(Graph().faces(), 6, 0.0);
  w.enable_filling();
  w.seed(std::vector<int32_t>{0});
  // J0 (at the surface) and J2 (behind it) break: only J0 is reached, and it only starts to fill.
  EXPECT_EQ(w.update(std::vector<int32_t>{0, 2}, {}, {}), 0);
  EXPECT_EQ(w.filling(), (std::vector<int32_t>{0}));
  EXPECT_EQ(w.advance_filling(std::vector<double>{0.6}, {}), 0);
  EXPECT_EQ(flags(w), (std::vector<int>{1, 0, 0, 0, 0, 0, 0, 0, 0}));
  // Full: both faces of J0 are wetted, and J2, now next to wetted faces, starts to fill.
  EXPECT_EQ(w.advance_filling(std::vector<double>{0.4}, {}), 2);
  EXPECT_EQ(flags(w), (std::vector<int>{1, 1, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(w.filling(), (std::vector<int32_t>{2}));
  // The state carries over exactly (checkpoints): the copy fills J2 like the original.
  WettedSurface copy(Graph().faces(), 6, 0.0);
  copy.enable_filling();
  copy.set_state(w.state(), "test");
  EXPECT_EQ(w.advance_filling(std::vector<double>{0.99}, {}), 0);
  EXPECT_EQ(copy.advance_filling(std::vector<double>{0.99}, {}), 0);
  EXPECT_EQ(w.advance_filling(std::vector<double>{0.01}, {}), 2);
  EXPECT_EQ(copy.advance_filling(std::vector<double>{0.01}, {}), 2);
  EXPECT_EQ(flags(w), (std::vector<int>{1, 1, 1, 0, 0, 1, 1, 0, 0}));
  EXPECT_EQ(flags(copy), flags(w));
  EXPECT_TRUE(w.filling().empty());
  // A void wall is wetted at once: tet 2 (wetted J2-B) removed uncovers tet 3's J1-B (J1 intact).
  EXPECT_EQ(w.update({}, std::vector<int32_t>{2}, {}), 1);
  EXPECT_EQ(flags(w), (std::vector<int>{1, 1, 1, 0, 1, 1, 1, 0, 0}));
  // A state of another model is refused.
  WettedSurface other(Graph().faces(), 7, 0.0);
  other.enable_filling();
  EXPECT_THROW(other.set_state(w.state(), "test"), common::IoError);
}

// Reference: faces reachable from the seeds through broken-joint faces, by a plain BFS over an
// adjacency built here by brute force (two faces sharing two reference nodes).
std::set<int32_t> rebuild(const testing::BlockMesh& m, const SurfaceFaces& s,
                          const std::vector<int32_t>& seeds, const std::vector<uint8_t>& broken) {
  const int32_t nf = s.count();
  const auto shares_edge = [&](int32_t f, int32_t g) {
    int common = 0;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        common += m.node_origin[s.nodes[3 * f + i]] == m.node_origin[s.nodes[3 * g + k]];
    return common >= 2;
  };
  std::set<int32_t> wet(seeds.begin(), seeds.end());
  std::vector<int32_t> q(seeds.begin(), seeds.end());
  while (!q.empty()) {
    const int32_t f = q.back();
    q.pop_back();
    for (int32_t g = 0; g < nf; ++g)
      if (!wet.count(g) && s.joint[g] >= 0 && broken[s.joint[g]] && shares_edge(f, g)) {
        wet.insert(g);
        q.push_back(g);
      }
  }
  return wet;
}

TEST(WettedSurface, IncrementalEqualsFullRebuild) {
  const testing::BlockMesh m = testing::make_block_mesh(4, 3, 3, 0.01);
  const SurfaceFaces s =
      build_surface_faces(m.face_nodes, m.face_tet, m.joint_nodes, m.joint_tets, m.node_origin);
  const std::vector<int32_t> top = testing::faces_at_z(m, 0.0, 1e-12);
  ASSERT_EQ(top.size(), 24u);
  WettedSurface w(s, m.n_tets(), 0.0);
  w.seed(top);
  std::vector<int32_t> order(m.n_joints());
  for (int32_t j = 0; j < m.n_joints(); ++j) order[j] = j;
  std::mt19937_64 rng(9);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<uint8_t> broken(m.n_joints(), 0);
  size_t at = 0;
  bool grew_from_old_cracks = false;
  for (int batch = 0; at < order.size() / 2; ++batch) {
    std::vector<int32_t> now(order.begin() + at, order.begin() + std::min(order.size(), at + 17));
    at += now.size();
    for (int32_t j : now) broken[j] = 1;
    const int32_t added = w.update(now, {}, {});
    const std::set<int32_t> ref = rebuild(m, s, top, broken);
    std::set<int32_t> got;
    for (int32_t f = 0; f < s.count(); ++f)
      if (w.wetted()[f]) got.insert(f);
    EXPECT_EQ(got, ref) << "batch " << batch;
    if (added > 2 * static_cast<int32_t>(now.size())) grew_from_old_cracks = true;
  }
  EXPECT_TRUE(grew_from_old_cracks) << "the sequence should connect earlier, dry cracks";
}

// The flaw-network diagnostic: the listed joints of the top layer of a 3-layer block are all
// reached, down to the layer's floor (exactly h: its vertical joints end there); the bottom
// layer's joints are not, alone or beside the top layer's (the unlisted middle layer cuts
// them off); listing every joint reaches all of them, to the block's floor.
TEST(WettedSurface, ReachableJointsFollowOnlyTheListedJoints) {
  const double h = 0.01;
  const testing::BlockMesh m = testing::make_block_mesh(3, 3, 3, h);
  const SurfaceFaces s =
      build_surface_faces(m.face_nodes, m.face_tet, m.joint_nodes, m.joint_tets, m.node_origin);
  const std::vector<int32_t> top = testing::faces_at_z(m, 0.0, 1e-12);
  std::vector<int32_t> layer0, layer2, all;
  for (int32_t j = 0; j < m.n_joints(); ++j) {
    const int la = m.cell_of(m.joint_tets[2 * j])[2], lb = m.cell_of(m.joint_tets[2 * j + 1])[2];
    if (la == 0 && lb == 0) layer0.push_back(j);
    if (la == 2 && lb == 2) layer2.push_back(j);
    all.push_back(j);
  }
  ASSERT_FALSE(layer0.empty());
  ASSERT_EQ(layer0.size(), layer2.size());
  const JointReach r0 = reachable_joints(s, m.n_tets(), top, layer0, m.x0);
  EXPECT_EQ(r0.joints, static_cast<int32_t>(layer0.size()));
  EXPECT_NEAR(r0.depth, h, 1e-15);
  const JointReach r2 = reachable_joints(s, m.n_tets(), top, layer2, m.x0);
  EXPECT_EQ(r2.joints, 0);
  EXPECT_EQ(r2.depth, 0.0);
  std::vector<int32_t> both = layer0;
  both.insert(both.end(), layer2.begin(), layer2.end());
  const JointReach r02 = reachable_joints(s, m.n_tets(), top, both, m.x0);
  EXPECT_EQ(r02.joints, static_cast<int32_t>(layer0.size()));
  const JointReach ra = reachable_joints(s, m.n_tets(), top, all, m.x0);
  EXPECT_EQ(ra.joints, m.n_joints());
  EXPECT_NEAR(ra.depth, 3 * h, 1e-15);
}

TEST(WettedSurface, ClosedWettedCavityHasNoNetForce) {
  const testing::BlockMesh m = testing::make_block_mesh(3, 3, 3, 0.01);
  const SurfaceFaces s =
      build_surface_faces(m.face_nodes, m.face_tet, m.joint_nodes, m.joint_tets, m.node_origin);
  WettedSurface w(s, m.n_tets(), 0.0);
  w.seed(testing::faces_at_z(m, 0.0, 1e-12));
  std::vector<int32_t> centre;  // the 6 tets of the middle cube
  for (int32_t t = 0; t < m.n_tets(); ++t)
    if (m.tet_cell[t] == 1 + 3 * (1 + 3 * 1)) centre.push_back(t);
  ASSERT_EQ(centre.size(), 6u);
  EXPECT_EQ(w.update({}, centre, {}), 0);  // a dry, closed cavity: no pressure
  std::vector<int32_t> cavity;
  for (int32_t f = 0; f < s.count(); ++f)
    if (s.joint[f] >= 0 && w.active(f) && !w.active(s.n_boundary + ((f - s.n_boundary) ^ 1)))
      cavity.push_back(f);
  ASSERT_EQ(cavity.size(), 12u);  // 6 cube faces x 2 triangles
  w.seed(cavity);  // now fully wetted
  std::vector<int32_t> act;
  w.active_wetted_faces(act);
  for (int32_t f : cavity) EXPECT_TRUE(std::binary_search(act.begin(), act.end(), f));
  // Deformed configuration, uniform pressure: sum of -p n A over a closed surface vanishes.
  std::vector<double> x = m.x0;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  std::vector<double> jitter(3 * 64);  // per reference grid node, keeps the cavity closed
  for (double& j : jitter) j = u(rng);
  for (size_t i = 0; i < x.size() / 3; ++i)
    for (int k = 0; k < 3; ++k) x[3 * i + k] += jitter[3 * m.node_origin[i] + k];
  const double p = 2e7;
  std::vector<double> pq(3 * cavity.size(), p), f(9 * cavity.size());
  face_pressure_forces(s, cavity, x, pq, f);
  double net[3] = {0, 0, 0}, sum_abs = 0.0;
  for (size_t i = 0; i < f.size() / 3; ++i)
    for (int k = 0; k < 3; ++k) net[k] += f[3 * i + k];
  for (double v : f) sum_abs += std::abs(v);
  const double area = 6 * 0.01 * 0.01;
  EXPECT_GT(sum_abs, 0.5 * p * area);
  for (double v : net) EXPECT_LT(std::abs(v), 1e-9 * p * area);
}

}  // namespace
}  // namespace jetgroove::fdem
