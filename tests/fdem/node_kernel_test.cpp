// Node kernels' non-finite flag (the guard's check of x and v without a pass of its own) and
// the fused kernel's per-tet joint prefetch list.
#include "fdem/node_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

}  // namespace
}  // namespace jetgroove::fdem
