// Joints inside the tet + node sweep (SolverSettings::fuse_joints, issue 9 point 1): the same
// state bitwise as the separate joint kernel on a bar that cracks (1 against 2 threads with
// the sweep: Simulation.BitwiseIdenticalForOneAndTwoThreads, where the sweep is on by default).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kE = 50e9, kRho = 2500.0;

// Jointed bar fixed at x = 0, pulled at x = L past the tensile strength (joints soften and
// break, so the law's fallback path runs inside the sweep too), viscous damping on.
Model cracking_bar() {
  TetMesh mesh = testing::structured_box(12, 2, 2, 0.12, 0.02, 0.02);
  Model m;
  m.topo = build_topology(mesh, std::vector<uint8_t>(mesh.tet_count(), 0));
  m.laws = {make_tet_law(kRho, kE, 0.0)};
  m.joint_props = {{2e6, 4e6, 0.6, 20.0, 60.0, 10.0 * kE, 10.0 * kE}};
  m.damping_ratio = {0.05};
  finish_model(m);
  for (int32_t n : nodes_of_faces(m.topo, faces_on_plane(m.topo, 0, 0.0, 1e-9))) m.fixed[n] = kFixAll;
  PressureLoad l;
  l.name = "end";
  l.faces = faces_on_plane(m.topo, 0, 0.12, 1e-9);
  l.pressure = -3e6;
  l.scale = TimeFunction{{0, 2e-4, 4e-4}, {0, 1, 0}};
  m.loads.push_back(std::move(l));
  m.loads.back().prepare();
  return m;
}

struct RunState {
  std::vector<double> x, v, damage, residuals;
  int32_t damaged = 0;
  bool in_sweep = false;
};

RunState run(bool fuse_joints, int threads) {
  omp_set_num_threads(threads);
  SolverSettings ss;
  ss.audit_interval = 20;
  ss.audit_tolerance = 1.0;
  ss.thermo_interval = 1e9;
  ss.parallel_min = 0;  // really split the small model between the threads
  ss.fuse_joints = fuse_joints;
  Simulation sim(cracking_bar(), ss);
  sim.run(2e-4);
  RunState r{sim.x(), sim.v(), sim.joint_damage(), {}, 0, sim.joints_in_sweep()};
  for (const auto& a : sim.audits()) r.residuals.push_back(a.residual);
  r.damaged = sim.audits().back().broken_joints + sim.audits().back().softening_joints;
  return r;
}

bool same(const std::vector<double>& p, const std::vector<double>& q) {
  return p.size() == q.size() && std::memcmp(p.data(), q.data(), p.size() * sizeof(double)) == 0;
}

TEST(JointSweep, BitwiseEqualsTheSeparateJointKernel) {
  const RunState ref = run(false, 1);
  EXPECT_FALSE(ref.in_sweep);
  EXPECT_GT(ref.damaged, 0) << "the load must crack the bar";
  for (int threads : {1}) {
    const RunState s = run(true, threads);
    EXPECT_TRUE(s.in_sweep) << "every tet of the bar owns its nodes: the joints must go into the sweep";
    EXPECT_TRUE(same(ref.x, s.x)) << threads << " threads";
    EXPECT_TRUE(same(ref.v, s.v)) << threads << " threads";
    EXPECT_TRUE(same(ref.damage, s.damage)) << threads << " threads";
    EXPECT_TRUE(same(ref.residuals, s.residuals)) << threads << " threads";
  }
}

}  // namespace
}  // namespace jetgroove::fdem
