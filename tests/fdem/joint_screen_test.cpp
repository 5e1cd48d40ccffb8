// Bound-based joint screen (fdem.joints.screen_interval, issue 9 point 5): the bound flags every
// joint that reaches its strength surface within the window, and the screen leaves the
// results bitwise unchanged (a loaded block, a cracking bar, a checkpoint resume).
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "common/config.hpp"
#include "common/error.hpp"
#include "fdem/joint_kernel.hpp"
#include "fdem/settings.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"
#include "tests/fdem_joints/joint_rig.hpp"

namespace jetgroove::fdem {
namespace {

// The intact path's exact test (joint_point_law's fast path) at positions x.
bool passes_check(const std::array<double, 18>& x, double h, const JointProps& p) {
  const JointPointState st[kJointPoints] = {kIntactJointPoint, kIntactJointPoint, kIntactJointPoint};
  return joint_below_strength(x.data(), h, p, st, 1.0);
}

// A joint opened at a constant rate reaches T at a known step: the bound over a window that
// contains that step flags it; over a window 3x shorter than the time left it screens it.
TEST(JointScreen, BoundFlagsAJointOpenedToFailureWithinTheWindow) {
  const test::JointRig rig;
  const JointProps p = test::macro_props();
  const double h = 1e-3, kn = p.normal_penalty / h;
  const double gap_fail = p.tensile_strength / kn;            // opening at T [m]
  const double speed = 0.5, dt = 1e-9;                        // face B opens at 0.5 m/s
  const double gap0 = 0.2 * gap_fail;
  const int steps_to_fail = static_cast<int>(std::ceil((gap_fail - gap0) / (speed * dt)));
  const auto x0 = rig.positions(test::Vec3{0.0, 0.0, gap0});
  ASSERT_TRUE(passes_check(x0, h, p));
  for (int n : {steps_to_fail + 1, 2 * steps_to_fail}) {
    const auto xn = rig.positions(test::Vec3{0.0, 0.0, gap0 + n * speed * dt});
    EXPECT_FALSE(passes_check(xn, h, p)) << "the drive must fail the check within the window";
    EXPECT_GT(joint_screen_bound(x0.data(), h, p, speed * dt * n), kScreenLimit) << n << " steps";
  }
  const double short_window = speed * dt * steps_to_fail / 3.0;
  EXPECT_LT(joint_screen_bound(x0.data(), h, p, short_window), kScreenLimit)
      << "a window far from failure must be screened (else the screen never skips anything)";
}

// Random joints (gaps, slips, rotations of the rig, node velocities up to a speed) driven for
// a window of n steps: whenever any step's configuration fails the strength check, the bound
// at the window's start must exceed kScreenLimit. Both outcomes must occur (non-trivial test).
TEST(JointScreen, BoundFlagsEveryRandomDriveThatFailsWithinTheWindow) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const JointProps p = test::macro_props();
  const double h = 1e-3, gap_t = p.tensile_strength * h / p.normal_penalty;
  const double dt = 1e-9;
  const int n = 20;
  int failed = 0, screened = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    test::JointRig rig;
    rig.q = test::rotation({u(rng), u(rng), u(rng) + 1.5}, 3.0 * u(rng));
    std::array<test::Vec3, 3> g;
    for (auto& gi : g) gi = {2.0 * gap_t * u(rng), 2.0 * gap_t * u(rng), gap_t * (u(rng) - 0.5)};
    const auto x0 = rig.positions(g);
    if (!passes_check(x0, h, p)) continue;
    const double speed = std::pow(10.0, 2.0 * u(rng)) * 0.2;  // 2e-3 .. 20 m/s
    double vel[18];
    for (int i = 0; i < 18; i += 3) {  // each node at most `speed`
      double v[3] = {u(rng), u(rng), u(rng)};
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      for (int c = 0; c < 3; ++c) vel[i + c] = speed * std::abs(u(rng)) * v[c] / l;
    }
    bool fails = false;
    for (int k = 1; k <= n && !fails; ++k) {
      std::array<double, 18> xk = x0;
      for (int i = 0; i < 18; ++i) xk[i] += k * dt * vel[i];
      fails = !passes_check(xk, h, p);
    }
    const double bound = joint_screen_bound(x0.data(), h, p, speed * dt * n);
    if (fails) {
      ++failed;
      EXPECT_GT(bound, kScreenLimit) << "trial " << trial << ": fails within the window, bound " << bound;
    }
    screened += bound <= kScreenLimit;
  }
  std::printf("random drives: %d fail within the window (all flagged), %d screened\n", failed, screened);
  EXPECT_GT(failed, 50);
  EXPECT_GT(screened, 50);
}

constexpr double kE = 50e9, kRho = 2500.0;

// A jointed cube (strong joints) on a fixed base under a slowly rising top pressure.
Model loaded_block() {
  TetMesh mesh = testing::structured_box(3, 3, 3, 0.03, 0.03, 0.03);
  Model m;
  m.topo = build_topology(mesh, std::vector<uint8_t>(mesh.tet_count(), 0));
  m.laws = {make_tet_law(kRho, kE, 0.25)};
  m.joint_props = {{5e6, 10e6, 0.8, 20.0, 60.0, 10.0 * kE, 10.0 * kE}};
  finish_model(m);
  for (int32_t n : nodes_of_faces(m.topo, faces_on_plane(m.topo, 2, 0.0, 1e-9))) m.fixed[n] = kFixAll;
  PressureLoad l;
  l.name = "top";
  l.faces = faces_on_plane(m.topo, 2, 0.03, 1e-9);
  l.pressure = 2e6;
  l.scale = TimeFunction{{0, 1e-3}, {0, 1}};
  m.loads.push_back(std::move(l));
  m.loads.back().prepare();
  return m;
}

struct RunState {
  std::vector<double> x, v, damage, residuals;
  int64_t screened = 0;
  int32_t damaged = 0;
};

RunState capture(const Simulation& sim) {
  RunState r{sim.x(), sim.v(), sim.joint_damage(), {}, sim.screened_joint_evaluations(), 0};
  for (const auto& a : sim.audits()) r.residuals.push_back(a.residual);
  r.damaged = sim.audits().back().broken_joints + sim.audits().back().softening_joints;
  return r;
}

RunState run(Model m, int interval, double end_time) {
  SolverSettings ss;
  ss.audit_interval = 20;
  ss.audit_tolerance = 1.0;
  ss.thermo_interval = 1e9;
  ss.joint_screen_interval = interval;
  Simulation sim(std::move(m), ss);
  sim.run(end_time);
  return capture(sim);
}

bool same(const std::vector<double>& p, const std::vector<double>& q) {
  return p.size() == q.size() && std::memcmp(p.data(), q.data(), p.size() * sizeof(double)) == 0;
}

void expect_bitwise_equal(const RunState& a, const RunState& b, const char* what) {
  EXPECT_TRUE(same(a.x, b.x)) << what;
  EXPECT_TRUE(same(a.v, b.v)) << what;
  EXPECT_TRUE(same(a.damage, b.damage)) << what;
  EXPECT_TRUE(same(a.residuals, b.residuals)) << what;
}

// screen_interval 0, 10, 100: bitwise the same state, damage and audits, and the screen did
// skip checks (else the comparison would prove nothing).
TEST(JointScreen, CrackingBarIsBitwiseIdenticalWithTheScreen) {
  const RunState off = run(testing::cracking_bar(), 0, 2e-4);
  EXPECT_GT(off.damaged, 0) << "the load must crack the bar";
  for (int n : {10, 100}) {
    const RunState on = run(testing::cracking_bar(), n, 2e-4);
    std::printf("cracking bar, screen_interval %d: %lld screened joint evaluations, %d damaged joints\n", n,
                static_cast<long long>(on.screened), on.damaged);
    EXPECT_GT(on.screened, 0);
    expect_bitwise_equal(off, on, n == 10 ? "interval 10" : "interval 100");
  }
}

TEST(JointScreen, LoadedBlockIsBitwiseIdenticalWithTheScreen) {
  const RunState off = run(loaded_block(), 0, 3e-4);
  for (int n : {10, 100}) {
    const RunState on = run(loaded_block(), n, 3e-4);
    std::printf("loaded block, screen_interval %d: %lld screened joint evaluations\n", n,
                static_cast<long long>(on.screened));
    EXPECT_GT(on.screened, 0);
    expect_bitwise_equal(off, on, n == 10 ? "interval 10" : "interval 100");
  }
}

// A run saved mid-window and resumed (the screen is recomputed at the first resumed step)
// ends bitwise where the uninterrupted run does.
TEST(JointScreen, CheckpointResumeIsBitwiseIdentical) {
  SolverSettings ss;
  ss.audit_interval = 20;
  ss.audit_tolerance = 1.0;
  ss.thermo_interval = 1e9;
  ss.joint_screen_interval = 50;
  Simulation full(testing::cracking_bar(), ss), first(testing::cracking_bar(), ss), resumed(testing::cracking_bar(), ss);
  for (int i = 0; i < 1230; ++i) full.step();
  for (int i = 0; i < 615; ++i) first.step();  // mid-window
  const std::string file = (std::filesystem::temp_directory_path() / "jetgroove_joint_screen_ckpt.h5").string();
  {
    H5::H5File f(file, H5F_ACC_TRUNC);
    H5::Group g = f.createGroup("simulation");
    first.save_state(g);
  }
  {
    H5::H5File f(file, H5F_ACC_RDONLY);
    resumed.load_state(f.openGroup("simulation"));
  }
  std::filesystem::remove(file);
  while (resumed.step_count() < full.step_count()) resumed.step();
  EXPECT_GT(full.screened_joint_evaluations(), 0);
  expect_bitwise_equal(capture(full), capture(resumed), "resumed");
}

// fdem.joints.screen_interval: default 0 (off), an integer number of steps, negative refused.
TEST(JointScreen, ScreenIntervalKeyIsParsed) {
  const auto parse = [](const std::string& extra) {
    const std::string yaml = R"(fdem:
  mesh: {source: box, domain: [-1e-3, -1e-3, -1e-3, 1e-3, 1e-3, 0], h_coarse: 1e-3}
  material: {density: 2630, youngs_modulus: 67.3e9, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9e6, cohesion: 22.9e6, tan_phi: 1.08, g_ic: 0.1, g_iic: 1)" +
                             extra + R"(}
  time: {end_time: 1e-7}
  loads: {constraints: [{faces: zmin}], jet: false}
)";
    const auto root = common::KeySpec::map("", "test", {fdem_schema()});
    const auto cfg = common::Config::parse(yaml, "joint_screen_test", root);
    return parse_fdem_settings(cfg.root().map("fdem"));
  };
  EXPECT_EQ(parse("").solver.joint_screen_interval, 0);
  EXPECT_EQ(parse(", screen_interval: 25").solver.joint_screen_interval, 25);
  EXPECT_THROW(parse(", screen_interval: -1"), common::ConfigError);
}

}  // namespace
}  // namespace jetgroove::fdem
