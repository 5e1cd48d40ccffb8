// Integrator tests: bar wave speed with and without joints (acceptance 2), energy audit over a
// loading-unloading run with cracking and the too-large-dt guard (acceptance 5), and bitwise
// identical results for 1 and 2 OpenMP threads (acceptance 6).
#include "fdem/simulation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "common/error.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kE = 50e9, kRho = 2500.0;
const JointProps kStrong{1e12, 1e12, 1.0, 1e6, 1e6, 2.0 * kE, 2.0 * kE};

// Bar along x, [0, L] x [0, w] x [0, w], cubes of size w / 2.
Model bar(int nx, double len, double w, bool jointed, const JointProps& jp) {
  TetMesh mesh = testing::structured_box(nx, 2, 2, len, w, w);
  Model m;
  m.topo = build_topology(mesh, std::vector<uint8_t>(mesh.tet_count(), jointed ? 0 : 1));
  m.laws = {make_tet_law(kRho, kE, 0.0)};
  m.joint_props = {jp};
  return m;
}

PressureLoad end_load(const Model& m, double x, double p, TimeFunction tf) {
  PressureLoad l;
  l.name = "end";
  l.faces = faces_on_plane(m.topo, 0, x, 1e-9);
  l.pressure = p;
  l.scale = std::move(tf);
  return l;
}

// Mean x-velocity of the nodes in the plane x = xs.
double station_velocity(const Simulation& s, double xs) {
  double sum = 0;
  int n = 0;
  for (int32_t i = 0; i < s.model().topo.n_nodes; ++i)
    if (std::abs(s.model().topo.x0[3 * i] - xs) < 1e-9) {
      sum += s.v()[3 * i];
      ++n;
    }
  return sum / n;
}

// Step load at x = 0; times at which the mean velocity at x1 and x2 first reaches half the
// 1D plateau p / (rho c); returns the measured speed (x2 - x1) / (t2 - t1).
double measured_speed(Model m, double len, double c_expected) {
  const double p = 1e6;
  m.loads.push_back(end_load(m, 0.0, p, TimeFunction{{0.0, 1e-12}, {1.0, 1.0}}));
  SolverSettings ss;
  ss.audit_interval = 50;
  Simulation sim(std::move(m), ss);
  const double x1 = 0.25 * len, x2 = 0.75 * len, vhalf = 0.5 * p / (kRho * c_expected);
  double t1 = -1, t2 = -1;
  auto obs = [&](const Simulation& s) {
    if (t1 < 0 && station_velocity(s, x1) >= vhalf) t1 = s.time();
    if (t2 < 0 && station_velocity(s, x2) >= vhalf) t2 = s.time();
  };
  sim.run(1.1 * len / c_expected, obs, 1);
  EXPECT_GT(t1, 0);
  EXPECT_GT(t2, 0);
  return (x2 - x1) / (t2 - t1);
}

// Uniform-stress (Reuss) estimate of the bar modulus with joint compliance: each joint of
// area A, normal n and stiffness per area p / h adds A h (n_x^4 / p_n + n_x^2 (1 - n_x^2) / p_t)
// / V to the axial compliance.
double jointed_bar_modulus(const Model& m) {
  const Topology& t = m.topo;
  double vol = 0, comp = 0;
  for (double v : m.geom.volume) vol += v;
  for (int32_t j = 0; j < t.joint_count(); ++j) {
    const double* a = &t.x0[3 * t.joint_nodes[6 * j]];
    const double* b = &t.x0[3 * t.joint_nodes[6 * j + 1]];
    const double* c = &t.x0[3 * t.joint_nodes[6 * j + 2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                          e1[0] * e2[1] - e1[1] * e2[0]};
    const double a2 = std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
    const double nx2 = cr[0] * cr[0] / (a2 * a2);
    const JointProps& p = m.joint_props[0];
    comp += 0.5 * a2 * m.joint_h[j] * (nx2 * nx2 / p.normal_penalty + nx2 * (1 - nx2) / p.tangential_penalty);
  }
  return 1.0 / (1.0 / kE + comp / vol);
}

// The three terms of the stable step and the name of the limiting one (PHYSICS.md 3).
TEST(TimeStep, TermsAndLimitingTermAreReported) {
  Model m = bar(4, 0.04, 0.02, true, JointProps{1e12, 1e12, 1.0, 1e6, 1e6, 100.0 * kE, kE});
  finish_model(m);
  const TimeStepEstimate e = estimate_time_step(m, 0.5);
  double h_min = 1e9, vh_min = 1e9;
  for (int32_t t = 0; t < m.topo.tet_count(); ++t) {
    h_min = std::min(h_min, m.geom.h[t]);
    vh_min = std::min(vh_min, m.geom.volume[t] / m.geom.h[t]);
  }
  EXPECT_DOUBLE_EQ(e.wave, 0.1 * h_min * std::sqrt(kRho / kE));
  EXPECT_DOUBLE_EQ(e.mass, 0.1 * std::sqrt(kRho * vh_min / kE));
  // joint term: the wave term with E -> max(p_n, p_t) = 100 E, over joint lengths
  double hj = 1e9;
  for (double h : m.joint_h) hj = std::min(hj, h);
  EXPECT_DOUBLE_EQ(e.joint, 0.1 * hj * std::sqrt(kRho / (100.0 * kE)));
  EXPECT_EQ(e.limiting, "joint penalty");
  EXPECT_DOUBLE_EQ(e.dt, 0.5 * e.joint);
  Model c = bar(4, 0.04, 0.02, false, kStrong);
  finish_model(c);
  EXPECT_EQ(estimate_time_step(c, 1.0).limiting, "element mass");
}

TEST(Simulation, BarWaveSpeedWithoutJoints) {
  const double len = 0.4, c0 = std::sqrt(kE / kRho);
  const double c = measured_speed(bar(40, len, 0.02, false, kStrong), len, c0);
  std::printf("bar wave speed without joints: measured %.2f m/s, sqrt(E/rho) %.2f m/s (%+.2f %%)\n",
              c, c0, 100.0 * (c / c0 - 1.0));
  // 2 %: acceptance 2; the lumped-mass front disperses but its half-amplitude point travels
  // at the long-wave speed sqrt(E/rho) (nu = 0 makes bar and P-wave speeds equal).
  EXPECT_NEAR(c / c0, 1.0, 0.02) << "measured " << c << " m/s, expected " << c0;
}

// Energy in the bar (kinetic + elastic) at the last audit, over the most it held; the largest
// audit residual over that energy.
double energy_left(const Simulation& sim, double* worst_residual) {
  double held = 0.0;
  for (const auto& a : sim.audits()) held = std::max(held, a.kinetic + a.elastic);
  *worst_residual = 0.0;
  for (const auto& a : sim.audits()) *worst_residual = std::max(*worst_residual, std::abs(a.residual) / held);
  return (sim.audits().back().kinetic + sim.audits().back().elastic) / held;
}

// P wave: a triangular pressure pulse (40 us, ~18 elements long) enters the bar at x = 0 and
// meets the far end x = L, free or absorbing (nu = 0: the bar is one-dimensional, c = c_p).
double p_pulse_energy_left(bool absorbing, double* worst_residual) {
  const double len = 0.4, c0 = std::sqrt(kE / kRho), tau = 40e-6;
  Model m = bar(40, len, 0.02, false, kStrong);
  m.loads.push_back(end_load(m, 0.0, 1e6, TimeFunction{{0.0, 0.5 * tau, tau}, {0.0, 1.0, 0.0}}));
  finish_model(m);
  if (absorbing) m.absorbing = make_absorbing_faces(m.topo, m.laws, m.tet_material, faces_on_plane(m.topo, 0, len, 1e-9));
  SolverSettings ss;
  ss.audit_interval = 10;
  Simulation sim(std::move(m), ss);
  sim.run(len / c0 + tau + 0.2 * len / c0);
  return energy_left(sim, worst_residual);
}

// S wave: a Hann pulse of transverse velocity v_y(x) (100 mm, 10 elements) in the middle of the
// bar, its lateral faces held in x (so the motion is a plane shear wave, c_s = sqrt(mu / rho)),
// splits into two pulses that meet both ends, free or absorbing.
double s_pulse_energy_left(bool absorbing, double* worst_residual) {
  const double len = 0.4, w = 0.02, cs = std::sqrt(0.5 * kE / kRho), x0 = 0.15, lp = 0.1;
  Model m = bar(40, len, w, false, kStrong);
  finish_model(m);
  std::vector<double> v(3 * static_cast<size_t>(m.topo.n_nodes), 0.0);
  for (int32_t i = 0; i < m.topo.n_nodes; ++i) {
    const double x = m.topo.x0[3 * i], y = m.topo.x0[3 * i + 1];
    if (std::abs(y) < 1e-9 || std::abs(y - w) < 1e-9) m.fixed[i] |= kFixX;
    if (x > x0 && x < x0 + lp) v[3 * i + 1] = 0.05 * (1.0 - std::cos(2.0 * M_PI * (x - x0) / lp));
  }
  if (absorbing) {
    std::vector<int32_t> ends = faces_on_plane(m.topo, 0, 0.0, 1e-9), far = faces_on_plane(m.topo, 0, len, 1e-9);
    ends.insert(ends.end(), far.begin(), far.end());
    m.absorbing = make_absorbing_faces(m.topo, m.laws, m.tet_material, ends);
  }
  SolverSettings ss;
  ss.audit_interval = 10;
  Simulation sim(std::move(m), ss);
  sim.set_velocities(v);
  sim.run((len - x0) / cs + 0.2 * len / cs);
  return energy_left(sim, worst_residual);
}

// The absorbing boundary (fdem.loads.absorbing): a pulse that meets a free end stays in the
// bar; at an absorbing end it leaves. Tolerances: the Lysmer dashpot is exact for the continuum
// at normal incidence; on the lumped-mass chain the end's half mass and the dispersion give an
// amplitude reflection of about omega h / (4 c) (~0.09 for the P pulse's 25 kHz, h 10 mm, c
// 4472 m/s; ~0.1 for the S pulse): ~1 % of the energy, bounded by 2 % (an impedance off by a
// factor 1.5 reflects 4 %, by 2 some 11 %); a free end keeps more than 95 %. The audit closes
// as for any load (the dashpots' work is external work): 1e-3 of the energy held.
TEST(Simulation, AbsorbingEndsLetPAndSPulsesLeave) {
  double r[4];
  const double p_free = p_pulse_energy_left(false, &r[0]), p_abs = p_pulse_energy_left(true, &r[1]);
  const double s_free = s_pulse_energy_left(false, &r[2]), s_abs = s_pulse_energy_left(true, &r[3]);
  std::printf("energy left in the bar: P pulse free end %.4f, absorbing %.4f; S pulse free ends %.4f, absorbing %.4f "
              "(audit residuals %.1e %.1e %.1e %.1e)\n", p_free, p_abs, s_free, s_abs, r[0], r[1], r[2], r[3]);
  EXPECT_GT(p_free, 0.95);
  EXPECT_LT(p_abs, 0.02);
  EXPECT_GT(s_free, 0.95);
  EXPECT_LT(s_abs, 0.02);
  for (double x : r) EXPECT_LT(x, 1e-3);
}

TEST(Simulation, BarWaveSlowDownWithJointsMatchesPenaltyCompliance) {
  const double len = 0.4, c0 = std::sqrt(kE / kRho);
  Model m = bar(40, len, 0.02, true, kStrong);
  finish_model(m);
  const double e_eff = jointed_bar_modulus(m);
  const double c_est = std::sqrt(e_eff / kRho);
  const double c = measured_speed(std::move(m), len, c_est);
  const double slow_est = 1.0 - c_est / c0, slow = 1.0 - c / c0;
  std::printf("jointed bar: c %.2f m/s, estimate %.2f m/s, slow-down %.4f vs estimate %.4f "
              "(ratio %.3f)\n", c, c_est, slow, slow_est, slow / slow_est);
  // 20 %: acceptance 2 (the Reuss estimate assumes uniform stress across the joints).
  EXPECT_NEAR(slow / slow_est, 1.0, 0.2)
      << "slow-down measured " << slow << ", estimated " << slow_est << " (c " << c
      << " m/s, estimate " << c_est << ")";
}

// Jointed bar fixed at x = 0 and pulled at x = L by a suction ramped up past the tensile
// strength and back to zero: joints crack, the audit must close.
Model cracking_bar(double damping_ratio) {
  const JointProps weak{2e6, 4e6, 0.6, 20.0, 60.0, 10.0 * kE, 10.0 * kE};
  Model m = bar(12, 0.12, 0.02, true, weak);
  m.damping_ratio = {damping_ratio};
  finish_model(m);
  for (int32_t n : nodes_of_faces(m.topo, faces_on_plane(m.topo, 0, 0.0, 1e-9))) m.fixed[n] = kFixAll;
  m.loads.push_back(end_load(m, 0.12, -3e6, TimeFunction{{0, 2e-4, 4e-4}, {0, 1, 0}}));
  m.loads.back().prepare();
  return m;
}

TEST(Simulation, EnergyAuditClosesOverLoadingUnloadingWithCracking) {
  SolverSettings ss;
  ss.audit_interval = 20;
  ss.audit_tolerance = 0.05;  // the run must not stop; the assertion below is the 1 % target
  Simulation sim(cracking_bar(0.05), ss);
  sim.run(5e-4);
  const EnergyAudit& a = sim.audits().back();
  EXPECT_GT(a.broken_joints + a.softening_joints, 0) << "the load must crack the bar";
  EXPECT_GT(a.fracture, 0.0);
  double worst = 0, wmax = 0;
  for (const auto& e : sim.audits()) {
    worst = std::max(worst, std::abs(e.residual));
    wmax = std::max(wmax, std::abs(e.external));
  }
  std::printf("audit: %zu audits, max |residual| / input work = %.3e, fracture %.3e J, broken "
              "%d, softening %d, input work %.3e J\n", sim.audits().size(), worst / wmax,
              a.fracture, a.broken_joints, a.softening_joints, wmax);
  EXPECT_LT(worst / wmax, 0.01) << "max |residual| " << worst << " J, input work " << wmax;
}

TEST(Simulation, TooLargeTimeStepIsCaught) {
  SolverSettings ss;
  ss.audit_interval = 20;
  Simulation sim(cracking_bar(0.0), ss);
  sim.set_dt(30.0 * sim.dt());
  EXPECT_THROW(sim.run(5e-4), common::NumericsError);
}

// End state of a cracking-bar run (audits every 20 steps), for bitwise comparisons.
struct BarRun {
  std::vector<double> x, v, damage, residuals;
};

BarRun run_cracking_bar(SolverSettings ss, bool expect_fused) {
  ss.audit_interval = 20;
  ss.audit_tolerance = 1.0;
  Simulation sim(cracking_bar(0.05), ss);
  EXPECT_EQ(sim.fused_tet_count() > 0, expect_fused);
  sim.run(2e-4);
  EXPECT_GT(sim.audits().back().softening_joints + sim.audits().back().broken_joints, 0);
  BarRun r{sim.x(), sim.v(), sim.joint_damage(), {}};
  for (const auto& a : sim.audits()) r.residuals.push_back(a.residual);
  return r;
}

void expect_bitwise_equal(const BarRun& a, const BarRun& b) {
  const auto same = [](const std::vector<double>& p, const std::vector<double>& q) {
    return p.size() == q.size() && std::memcmp(p.data(), q.data(), p.size() * sizeof(double)) == 0;
  };
  EXPECT_TRUE(same(a.x, b.x));
  EXPECT_TRUE(same(a.v, b.v));
  EXPECT_TRUE(same(a.damage, b.damage));
  EXPECT_TRUE(same(a.residuals, b.residuals));
}

TEST(Simulation, BitwiseIdenticalForOneAndTwoThreads) {
  SolverSettings ss;
  ss.parallel_min = 0;  // really split the small test model between the threads
  omp_set_num_threads(1);
  const BarRun one = run_cracking_bar(ss, true);
  omp_set_num_threads(2);
  expect_bitwise_equal(one, run_cracking_bar(ss, true));
}

// The fused tet + node kernel (tet_node_update) against the separate tet and node kernels:
// the same sums in the same order, so bitwise the same state, damage and audits, on a run
// that cracks (softening and fallback joints) with viscous damping on (the cracking bar).
TEST(Simulation, FusedTetNodeKernelBitwiseEqualsSeparateKernels) {
  SolverSettings fused, separate;
  separate.fuse_tets_nodes = false;
  expect_bitwise_equal(run_cracking_bar(fused, true), run_cracking_bar(separate, false));
}

}  // namespace
}  // namespace jetgroove::fdem
