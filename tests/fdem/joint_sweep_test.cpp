// Joints inside the tet + node sweep (SolverSettings::fuse_joints, issue 9 point 1): the same
// state bitwise as the separate joint kernel on a bar that cracks, with the sweep at 1 and at 2
// threads (the sweep is off by default, so Simulation.BitwiseIdenticalForOneAndTwoThreads does
// not cover it).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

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
  Simulation sim(testing::cracking_bar(), ss);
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
  for (int threads : {1, 2}) {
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
