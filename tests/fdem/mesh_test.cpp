// Mesh generation (gmsh box with a refined zone, disc), .msh reading, the quality check, and
// the FDEM topology built on top (issue 5, "What to build" 1-2).
#include "fdem/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "fdem/tet_kernel.hpp"
#include "fdem/topology.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

double tet_volume(const TetMesh& m, int32_t t) {
  const int32_t* n = &m.tets[4 * t];
  const double* p = &m.x[3 * n[0]];
  double e[3][3];
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) e[c][k] = m.x[3 * n[c + 1] + k] - p[k];
  return (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
          e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
          e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) / 6.0;
}

TEST(Mesh, BoxWithRefinedZoneFillsTheBoxAndIsFinerInside) {
  BoxMeshSpec s;
  s.domain = {{0, 0, -1}, {1, 1, 0}};
  s.refined = {{0, 0, -0.3}, {0.3, 0.3, 0}};
  s.h_coarse = 0.25;
  s.h_fine = 0.06;
  s.transition = 0.1;
  const TetMesh m = generate_box_mesh(s);
  double vol = 0, h_in = 0, h_out = 0;
  int n_in = 0, n_out = 0;
  Topology topo = build_topology(m, std::vector<uint8_t>(m.tet_count(), 1));
  for (int32_t t = 0; t < m.tet_count(); ++t) {
    const double v = tet_volume(m, t);
    ASSERT_GT(v, 0.0);
    vol += v;
    double c[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) c[k] += 0.25 * m.x[3 * m.tets[4 * t + a] + k];
    const double h = tet_mean_edge(topo, t);
    if (s.refined.contains(c)) {
      h_in += h;
      ++n_in;
    } else if (c[0] > 0.6 || c[1] > 0.6) {
      h_out += h;
      ++n_out;
    }
  }
  EXPECT_NEAR(vol, 1.0, 1e-10);  // exact: flat faces
  ASSERT_GT(n_in, 0);
  ASSERT_GT(n_out, 0);
  EXPECT_LT(h_in / n_in, 0.5 * h_out / n_out);
  EXPECT_GT(mesh_quality(m, 0.05).min_quality, 0.05);
}

// Mean edge of the tets with centroid within r_in of (0.2, -0.1) and above z = -0.45, and of
// those beyond r_out or below z_out; the volume of all.
struct ZoneEdges {
  double h_in = 0, h_out = 0, vol = 0;
  int n_in = 0, n_out = 0;
};
ZoneEdges zone_edges(const TetMesh& m, double r_in, double r_out, double z_out) {
  const Topology topo = build_topology(m, {});
  ZoneEdges z;
  for (int32_t t = 0; t < m.tet_count(); ++t) {
    z.vol += tet_volume(m, t);
    double c[3] = {0, 0, 0};
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) c[k] += 0.25 * m.x[3 * m.tets[4 * t + a] + k];
    const double r = std::hypot(c[0] - 0.2, c[1] + 0.1);
    if (r < r_in && c[2] > -0.45) {
      z.h_in += tet_mean_edge(topo, t);
      ++z.n_in;
    } else if (r > r_out || c[2] < z_out) {
      z.h_out += tet_mean_edge(topo, t);
      ++z.n_out;
    }
  }
  z.h_in /= std::max(1, z.n_in);
  z.h_out /= std::max(1, z.n_out);
  return z;
}

// The cylinder refinement about a vertical axis: tets inside have the size a box refinement of
// the same target gives (gmsh's mean edge is ~1.3 x the size field either way), tets beyond the
// transition are near h_coarse.
TEST(Mesh, BoxWithRefinedCylinderIsFinerNearTheAxis) {
  BoxMeshSpec s;
  s.domain = {{-1, -1, -1}, {1, 1, 0}};
  s.h_coarse = 0.4;
  s.cylinder = {0.2, -0.1, 0.35, -0.5, 0.0, 0.08, 0.2};
  const ZoneEdges cyl = zone_edges(generate_box_mesh(s), 0.3, 0.75, -0.9);
  BoxMeshSpec b = s;
  b.cylinder = {};
  b.refined = {{-0.15, -0.45, -0.5}, {0.55, 0.25, 0.0}};
  b.h_fine = 0.08;
  b.transition = 0.2;
  const ZoneEdges box = zone_edges(generate_box_mesh(b), 0.3, 0.75, -0.9);
  std::printf("mean edge near the axis: cylinder field %.4f (%d tets), box field %.4f; "
              "outside %.4f\n", cyl.h_in, cyl.n_in, box.h_in, cyl.h_out);
  EXPECT_NEAR(cyl.vol, 4.0, 1e-10);  // exact: flat faces
  ASSERT_GT(cyl.n_in, 100);
  ASSERT_GT(cyl.n_out, 10);
  // same target size: the same mesh density to gmsh's scatter (~10 % between meshes)
  EXPECT_NEAR(cyl.h_in / box.h_in, 1.0, 0.1);
  EXPECT_GT(cyl.h_out, 0.8 * s.h_coarse);
}

TEST(Mesh, DiscHasItsVolume) {
  const TetMesh m = generate_disc_mesh({5e-3, 2e-3, 0.7e-3});
  double vol = 0;
  for (int32_t t = 0; t < m.tet_count(); ++t) vol += tet_volume(m, t);
  // the faceted circle of edge ~h loses ~ (h/R)^2 / 12 of its area per unit: < 1 % here
  EXPECT_NEAR(vol / (M_PI * 25e-6 * 2e-3), 1.0, 0.01);
  for (int32_t i = 0; i < m.node_count(); ++i)
    EXPECT_LE(std::hypot(m.x[3 * i], m.x[3 * i + 1]), 5e-3 * (1 + 1e-9));
}

TEST(Mesh, ReadsMshAndRejectsInvertedElements) {
  const TetMesh m = read_msh("tests/data/fdem/two_tets.msh");
  ASSERT_EQ(m.tet_count(), 2);
  EXPECT_EQ(m.tet_tag[0], 1);
  EXPECT_NO_THROW(check_mesh_quality(m, 0.05, "two_tets.msh"));
  const TetMesh bad = read_msh("tests/data/fdem/inverted_tet.msh");
  EXPECT_EQ(mesh_quality(bad, 0.05).inverted, 1);
  try {
    check_mesh_quality(bad, 0.05, "inverted_tet.msh");
    ADD_FAILURE() << "an inverted tet must be rejected";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tet 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_msh("tests/data/fdem/missing.msh"), common::IoError);
}

TEST(Topology, FracturableTetsOwnNodesAndEveryInteriorFaceIsAJoint) {
  const TetMesh m = testing::structured_box(2, 2, 2, 1, 1, 1);
  const Topology t = build_topology(m, {});
  EXPECT_EQ(t.n_nodes, 4 * m.tet_count());
  // 48 tets x 4 faces = 2 interior + boundary; boundary = 6 sides x 4 squares x 2 triangles
  EXPECT_EQ(t.face_count(), 48);
  EXPECT_EQ(t.joint_count(), (4 * m.tet_count() - 48) / 2);
  const TetGeometry g = make_tet_geometry(t);
  for (int32_t j = 0; j < t.joint_count(); ++j) {
    const int32_t* n = &t.joint_nodes[6 * j];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) EXPECT_EQ(t.x0[3 * n[i] + k], t.x0[3 * n[3 + i] + k]);
    // face A normal points into tet B
    const double* a = &t.x0[3 * n[0]];
    double e1[3], e2[3], cb[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      e1[k] = t.x0[3 * n[1] + k] - a[k];
      e2[k] = t.x0[3 * n[2] + k] - a[k];
      for (int c = 0; c < 4; ++c) cb[k] += 0.25 * t.x0[3 * t.tet_nodes[4 * t.joint_tets[2 * j + 1] + c] + k];
    }
    const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                           e1[0] * e2[1] - e1[1] * e2[0]};
    EXPECT_GT(nrm[0] * (cb[0] - a[0]) + nrm[1] * (cb[1] - a[1]) + nrm[2] * (cb[2] - a[2]), 0.0);
  }
  // each node has exactly one tet slot; gather lists are ascending
  for (int32_t i = 0; i < t.n_nodes; ++i) {
    EXPECT_EQ(t.tet_inc.offset[i + 1] - t.tet_inc.offset[i], 1);
    for (int32_t p = t.joint_inc.offset[i] + 1; p < t.joint_inc.offset[i + 1]; ++p)
      EXPECT_LT(t.joint_inc.slot[p - 1], t.joint_inc.slot[p]);
  }
}

TEST(Topology, ContinuumZoneSharesNodesAndIsTiedByJoints) {
  const TetMesh m = testing::structured_box(2, 1, 1, 2, 1, 1);
  std::vector<uint8_t> zone(m.tet_count());
  for (int32_t e = 0; e < m.tet_count(); ++e) zone[e] = e < 6 ? 0 : 1;  // first cube fracturable
  const Topology t = build_topology(m, zone);
  // 6 fracturable tets own 24 nodes; the continuum cube shares its 8 mesh nodes
  EXPECT_EQ(t.n_nodes, 24 + 8);
  // joints: interior faces of cube 1 (6 x 4 - 12 boundary... ) counted by construction:
  // every face with a fracturable tet on either side, none inside the continuum cube
  int inside_cont = 0, interface = 0;
  for (int32_t j = 0; j < t.joint_count(); ++j) {
    const bool ca = zone[t.joint_tets[2 * j]] == 1, cb = zone[t.joint_tets[2 * j + 1]] == 1;
    inside_cont += ca && cb;
    interface += ca != cb;
  }
  EXPECT_EQ(inside_cont, 0);
  EXPECT_EQ(interface, 2);  // the shared square x = 1 is two triangles
}

}  // namespace
}  // namespace jetgroove::fdem
