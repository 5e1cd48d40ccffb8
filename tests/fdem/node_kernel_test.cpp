// Node kernels' non-finite flag (the guard's check of x and v without a pass of its own), the
// fused kernel's per-tet joint prefetch list and its per-tet joint codes.
#include "fdem/node_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "fdem/model.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

// A fully jointed 3x3x3 box (every tet owns its nodes) at rest, no loads.
struct Block {
  Model m;
  std::vector<double> x, v, f_tet, f_joint, f_face, w_ext, w_damp, visc;
  std::vector<int32_t> codes, pf, tets;
  Block() {
    TetMesh mesh = testing::structured_box(3, 3, 3, 0.3, 0.3, 0.3);
    m.topo = build_topology(mesh, std::vector<uint8_t>(mesh.tet_count(), 0));
    m.laws = {make_tet_law(2600.0, 50e9, 0.25)};
    m.joint_props = {{10e6, 20e6, 1.0, 10.0, 30.0, 500e9, 500e9}};
    finish_model(m);
    x = m.topo.x0;
    v.assign(x.size(), 0.0);
    f_tet.assign(12 * size_t(m.topo.tet_count()), 0.0);
    f_joint.assign(18 * size_t(m.topo.joint_count()), 0.0);  // compact: 9 per joint used
    f_face.assign(9 * size_t(m.topo.face_count()), 0.0);
    w_ext.assign(m.topo.n_nodes, 0.0);
    w_damp.assign(m.topo.n_nodes, 0.0);
    visc.assign(m.topo.tet_count(), 0.0);
    codes = make_joint_codes(m.topo);
    pf = make_tet_joint_prefetch(m.topo);
    for (int32_t t = 0; t < m.topo.tet_count(); ++t) tets.push_back(t);
  }
  TetKernelView tk() {
    TetKernelView k = model_tet_view(m);
    k.x = x.data();
    k.v = v.data();
    k.f_slot = f_tet.data();
    k.visc_work = visc.data();
    return k;
  }
  NodeKernelView nk(uint8_t* flag) {
    NodeKernelView k = model_node_view(m);
    k.f_tet = f_tet.data();
    k.f_joint = f_joint.data();
    k.joint_compact = true;
    k.joint_code = codes.data();
    k.f_face = f_face.data();
    k.x = x.data();
    k.v = v.data();
    k.w_ext = w_ext.data();
    k.w_damp = w_damp.data();
    k.tet_prefetch = pf.data();
    k.nonfinite = flag;
    return k;
  }
  // The independent check: a pass over every x and v.
  bool any_nonfinite() const {
    for (size_t i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]) || !std::isfinite(v[i])) return true;
    return false;
  }
};

constexpr double kDt = 1e-9;  // [s]

// One step of each kernel from the same state: the fused kernel, the separate node kernel, and
// the fused kernel as one range; each flag must equal the pass over the state it wrote.
void expect_flags(const Block& start, bool expected) {
  for (int kernel = 0; kernel < 3; ++kernel) {
    Block b = start;
    uint8_t flag = 0;
    const NodeKernelView k = b.nk(&flag);
    const int32_t nt = static_cast<int32_t>(b.tets.size());
    if (kernel == 0) tet_node_update(b.tk(), b.tets.data(), nt, k, kDt);
    if (kernel == 1) node_update(k, kDt);
    if (kernel == 2) flag = tet_node_update_range(b.tk(), b.tets.data(), nt, 0, nt, k, kDt).nonfinite ? 1 : 0;
    EXPECT_EQ(b.any_nonfinite(), expected) << "kernel " << kernel;
    EXPECT_EQ(flag != 0, expected) << "kernel " << kernel;
  }
}

// The joint force slot read by face-B node 1 of joint j, component 1 (compact layout).
int32_t node_of_joint_slot(const Block& b, int32_t j) { return b.m.topo.joint_nodes[6 * j + 4]; }

TEST(NodeKernel, NonFiniteFlagEqualsAPassOverTheWrittenPositionsAndVelocities) {
  Block rest;
  ASSERT_TRUE(rest.m.topo.joint_count() > 0);
  expect_flags(rest, false);

  Block nan_force = rest;  // a NaN joint force reaches the velocity and position of its node
  nan_force.f_joint[9 * 5 + 4] = std::numeric_limits<double>::quiet_NaN();
  expect_flags(nan_force, true);

  const int32_t i = node_of_joint_slot(rest, 7);
  Block inf_v = rest;  // an infinite velocity on a free node
  inf_v.v[3 * i + 2] = std::numeric_limits<double>::infinity();
  expect_flags(inf_v, true);

  Block held = inf_v;  // the same node fully held: v becomes 0 and x stays finite
  held.m.fixed[i] = kFixAll;
  expect_flags(held, false);
}

// make_tet_joint_prefetch: each tet's list holds the offsets 9 j of exactly the joints on its
// faces (as tet A or tet B), the rest -1.
TEST(NodeKernel, TetJointPrefetchListsTheJointsOfEachTet) {
  const Block b;
  const Topology& t = b.m.topo;
  std::vector<std::vector<int32_t>> expected(t.tet_count());
  for (int32_t j = 0; j < t.joint_count(); ++j)
    for (int s = 0; s < 2; ++s) expected[t.joint_tets[2 * j + s]].push_back(9 * j);
  int64_t listed = 0;
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    std::vector<int32_t> got;
    for (int a = 0; a < 4; ++a)
      if (b.pf[4 * e + a] >= 0) got.push_back(b.pf[4 * e + a]);
    EXPECT_EQ(got, expected[e]) << "tet " << e;
    listed += static_cast<int64_t>(got.size());
  }
  EXPECT_EQ(listed, 2 * int64_t(t.joint_count()));
}

// Decodes corner a of tet e from make_tet_joint_codes into (f_joint offset, face-A flag) per
// slot, in slot order, against the incidence gather codes of its node (make_joint_codes): the
// same list, so the coded gather sums the same terms in the same order.
std::vector<std::pair<int32_t, int>> decode_corner(uint64_t code, const int32_t* row, int a) {
  std::vector<std::pair<int32_t, int>> out;
  for (int k = 0; k < 3; ++k) {
    const uint32_t q = static_cast<uint32_t>(code >> (16 * a + 5 * k)) & 31u, b = (q >> 2) & 3u;
    if (b != 3u) out.emplace_back(row[q & 3u] + 3 * static_cast<int32_t>(b), static_cast<int>(q >> 4));
  }
  return out;
}

std::vector<std::pair<int32_t, int>> incidence_corner(const Topology& t, const std::vector<int32_t>& codes,
                                                      int32_t i) {
  std::vector<std::pair<int32_t, int>> out;
  for (int32_t p = t.joint_inc.offset[i]; p < t.joint_inc.offset[i + 1]; ++p)
    out.emplace_back(codes[p] >> 1, codes[p] & 1);
  return out;
}

TEST(NodeKernel, TetJointCodesListEachCornersJointSlotsInIncidenceOrder) {
  const Block b;
  const Topology& t = b.m.topo;
  const std::vector<uint64_t> tc = make_tet_joint_codes(t, b.pf);
  int on_face = 0;
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    ASSERT_NE(tc[e], kNoTetJointCode) << "tet " << e << ": every tet of a jointed block owns its nodes";
    for (int a = 0; a < 4; ++a) {
      const int32_t i = t.tet_nodes[4 * e + a];
      EXPECT_EQ(decode_corner(tc[e], &b.pf[4 * e], a), incidence_corner(t, b.codes, i))
          << "tet " << e << " corner " << a;
      const bool face = t.face_inc.offset[i + 1] > t.face_inc.offset[i];
      EXPECT_EQ((tc[e] >> (16 * a + 15)) & 1u, face ? 1u : 0u) << "tet " << e << " corner " << a;
      on_face += face ? 1 : 0;
    }
  }
  EXPECT_GT(on_face, 0);  // the box's boundary corners exercise the face flag
}

// A continuum zone (shared nodes with the slots of other tets' joints, or none) next to the
// jointed one: a tet is either coded with its corners' incidence lists or not coded at all.
TEST(NodeKernel, TetJointCodesOfSharedNodesAreExactOrAbsent) {
  TetMesh mesh = testing::structured_box(3, 3, 3, 0.3, 0.3, 0.3);
  std::vector<uint8_t> zone(mesh.tet_count(), 0);
  for (int32_t e = 0; e < mesh.tet_count() / 2; ++e) zone[e] = 1;
  const Topology t = build_topology(mesh, zone);
  const std::vector<int32_t> codes = make_joint_codes(t), pf = make_tet_joint_prefetch(t);
  const std::vector<uint64_t> tc = make_tet_joint_codes(t, pf);
  int coded = 0;
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    if (tc[e] == kNoTetJointCode) continue;
    ++coded;
    for (int a = 0; a < 4; ++a)
      EXPECT_EQ(decode_corner(tc[e], &pf[4 * e], a), incidence_corner(t, codes, t.tet_nodes[4 * e + a])) << "tet " << e;
  }
  EXPECT_GT(coded, 0);
}

// The fused kernel with the codes against the incidence gather (tet_joint_code null), from a
// state with non-zero joint forces, boundary-face loads and velocities: bitwise the same x, v
// and work books.
TEST(NodeKernel, FusedKernelWithTetJointCodesEqualsTheIncidenceGatherBitwise) {
  Block start;
  for (size_t q = 0; q < start.f_joint.size(); ++q) start.f_joint[q] = 1e3 * std::sin(0.7 * double(q) + 0.3);
  for (size_t q = 0; q < start.f_face.size(); ++q) start.f_face[q] = 5e2 * std::cos(1.3 * double(q));
  for (size_t q = 0; q < start.v.size(); ++q) start.v[q] = 1e-2 * std::sin(2.1 * double(q));
  const std::vector<uint64_t> tc = make_tet_joint_codes(start.m.topo, start.pf);
  Block a = start, c = start;
  uint8_t fa = 0, fc = 0;
  const int32_t nt = static_cast<int32_t>(start.tets.size());
  tet_node_update(a.tk(), a.tets.data(), nt, a.nk(&fa), kDt);
  NodeKernelView kc = c.nk(&fc);
  kc.tet_joint_code = tc.data();
  tet_node_update(c.tk(), c.tets.data(), nt, kc, kDt);
  EXPECT_TRUE(a.x == c.x);
  EXPECT_TRUE(a.v == c.v);
  EXPECT_TRUE(a.w_ext == c.w_ext);
  EXPECT_TRUE(a.x != start.x);  // the forces moved the nodes
}

}  // namespace
}  // namespace jetgroove::fdem
