// The joint-to-contact hand-over (issue 6) and the block on an incline through Simulation
// (acceptance 1): a broken joint keeps the intact normal stiffness and gets friction, its
// tets stay out of potential contact (no doubled stiffness, nothing counted twice in the
// audit), an opened broken joint goes to potential contact without a force jump, so does a
// compressed one slid wide apart, and a block
// slides down a fixed base at g (sin th - mu cos th) or stays put, in both contact modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "fdem/node_kernel.hpp"
#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 1e-2;     // cube side [m]
constexpr double kRho = 2650;   // [kg/m3]
constexpr double kE = 50e9;     // [Pa]
constexpr double kG = 9.81;     // [m/s2]

bool upper(const Topology& t, int32_t tet) {
  double z = 0.0;
  for (int a = 0; a < 4; ++a) z += 0.25 * t.x0[3 * t.tet_nodes[4 * tet + a] + 2];
  return z > kH;
}

// Two stacked cubes of side kH (6 Kuhn tets each, every face jointed, joints too strong to
// break): the lower one is the base, the upper one the block, lifted by `lift` [m]. With
// fixed_base every base node is held.
Model stack(double lift, bool fixed_base) {
  const TetMesh mesh = testing::structured_box(1, 1, 2, kH, kH, 2 * kH);
  Model m;
  m.topo = build_topology(mesh, {});
  for (int32_t t = 0; t < m.topo.tet_count(); ++t)
    if (upper(m.topo, t))
      for (int a = 0; a < 4; ++a) m.topo.x0[3 * m.topo.tet_nodes[4 * t + a] + 2] += lift;
  m.laws = {make_tet_law(kRho, kE, 0.25)};
  m.damping_ratio = {0.0};
  m.joint_props = {{1e12, 3e12, 1.0, 1e6, 1e6, 10 * kE, 10 * kE}};
  finish_model(m);
  for (int32_t t = 0; t < m.topo.tet_count(); ++t)
    for (int a = 0; a < 4; ++a) {
      const int32_t n = m.topo.tet_nodes[4 * t + a];
      if (fixed_base ? !upper(m.topo, t) : m.topo.x0[3 * n + 2] < 1e-12) m.fixed[n] = kFixAll;
    }
  return m;
}

// Joints between the base and the block.
std::vector<int32_t> interface_joints(const Topology& t) {
  std::vector<int32_t> out;
  for (int32_t j = 0; j < t.joint_count(); ++j)
    if (upper(t, t.joint_tets[2 * j]) != upper(t, t.joint_tets[2 * j + 1])) out.push_back(j);
  return out;
}

FractureSettings contact_settings(double mu) {
  FractureSettings fs;
  fs.friction = mu;
  fs.removal.policy = RemovalPolicy::Free;  // nothing is removed: the region holds everything
  for (int k = 0; k < 3; ++k) {
    fs.removal.region_min[k] = -1.0;
    fs.removal.region_max[k] = 1.0;
  }
  fs.removal_interval = 10;
  return fs;
}

SolverSettings solver() { return testing::quiet_solver(); }

// Mass-weighted mean of the block's nodes: displacement (d = 0..2) or velocity (d = 3..5).
double block_mean(const Simulation& s, int d) {
  const Topology& t = s.model().topo;
  double sum = 0.0, mass = 0.0;
  for (int32_t i = 0; i < t.n_nodes; ++i) {
    if (s.model().fixed[i]) continue;
    bool in_block = false;
    for (int32_t tet = 0; tet < t.tet_count() && !in_block; ++tet)
      for (int a = 0; a < 4; ++a) in_block = in_block || (t.tet_nodes[4 * tet + a] == i && upper(t, tet));
    if (!in_block) continue;
    const double q = d < 3 ? s.x()[3 * i + d] - t.x0[3 * i + d] : s.v()[3 * i + d - 3];
    sum += s.model().mass[i] * q;
    mass += s.model().mass[i];
  }
  return sum / mass;
}

// Top of the block pressed by a sudden uniform pressure p [Pa] (base cell elastic, its bottom
// fixed); returns the vertical displacement history of the block's mean over `steps` steps
// and the largest audit residual. cut: pre-cut the interface; contact: chain with contact.
struct PressRun {
  std::vector<double> uz, x_end;  // [steps] [m], [3N] [m]
  double max_rel = 0.0;
  int32_t paired = 0, handed_over = 0;
  int32_t touching = 0;  // detected pairs whose tets overlap at the end
  double interface = 0.0, external = 0.0;  // last audit: joint elastic + contact work, external [J]
};

PressRun press(bool cut, bool contact, int steps, double dt) {
  Model m = stack(0.0, false);
  PressureLoad top;
  top.name = "press";
  top.faces = faces_on_plane(m.topo, 2, 2 * kH, 1e-12);
  top.pressure = 50e6;
  top.scale = TimeFunction{{0.0, 0.5 * steps * dt}, {0.0, 1.0}};  // ramp: no dynamic tension
  m.loads.push_back(top);
  Simulation sim(std::move(m), solver());
  if (contact) sim.enable_fracture(contact_settings(10.0), CraterSettings{}, "", true);
  if (cut) sim.precut_joints(interface_joints(sim.model().topo));
  sim.set_dt(dt);  // the same step in every run (contact may lower the estimate)
  PressRun r;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    r.uz.push_back(block_mean(sim, 2));
    if (!sim.audits().empty()) r.max_rel = std::max(r.max_rel, sim.audits().back().relative);
  }
  r.interface = sim.audits().back().joint_elastic + sim.audits().back().contact;
  r.external = sim.audits().back().external;
  r.x_end = sim.x();
  for (size_t i = 0; i < r.x_end.size(); ++i) r.x_end[i] -= sim.model().topo.x0[i];
  if (contact) {
    const Topology& t = sim.model().topo;
    const auto* cf = sim.crater()->contact_forces_state();
    r.paired = static_cast<int32_t>(sim.crater()->paired_joints().size());
    r.handed_over = sim.crater()->handed_over();
    for (int32_t p = 0; p < cf->pair_count(); ++p) {
      const int32_t a = cf->pairs()[2 * p], b = cf->pairs()[2 * p + 1];
      double xa[12], xb[12], f[24];
      for (int c = 0; c < 4; ++c)
        for (int d = 0; d < 3; ++d) {
          xa[3 * c + d] = sim.x()[3 * t.tet_nodes[4 * a + c] + d];
          xb[3 * c + d] = sim.x()[3 * t.tet_nodes[4 * b + c] + d];
        }
      r.touching += potential_contact(xa, xb, cf->law().normal_penalty, f).touching;
    }
  }
  return r;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b, double* scale) {
  double d = 0.0, s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    s = std::max(s, std::abs(a[i]));
  }
  *scale = s;
  return d;
}

TEST(ContactHandOver, BrokenJointUnderCompressionKeepsTheIntactStiffnessAndIsNotContactedTwice) {
  // A 50 MPa press ramped onto the block (ramped so that no interface point goes into dynamic
  // tension): the interface stays in compression and, with mu = 10, in stick, so a pre-cut
  // interface with contact on must move exactly like the intact one: the broken law keeps
  // the intact k_n, the bonded friction replays the intact tangential penalty from zero slip,
  // and no potential contact acts between tets held by bonded joints (doubling would add
  // ~8 p_c / h per area to k_n). The interface energy (joint elastic + contact work) must
  // equal the intact joint's elastic energy: nothing counted twice. Tolerances: round-off of
  // a different summation order (1e-9 of the displacement scale); for the energy, the contact
  // term is a time integral of the friction power (trapezoid in v, error O((omega dt)^2) of the
  // tangential energy) against the joint's exact stored energy: 1e-5 of the external work.
  const int steps = 400;
  const double dt = 2e-8;  // [s] below every estimate here (contact term 2.9e-8 s)
  const PressRun intact = press(false, false, steps, dt), paired = press(true, true, steps, dt);
  const PressRun frictionless = press(true, false, steps, dt);
  const PressRun intact_contact = press(false, true, steps, dt);
  double sz = 0.0, su = 0.0, s2 = 0.0;
  const double dz = max_abs_diff(intact.uz, paired.uz, &sz);
  const double du = max_abs_diff(intact.x_end, paired.x_end, &su);
  const double du_free = max_abs_diff(intact.x_end, frictionless.x_end, &s2);
  const double du_contact = max_abs_diff(intact.x_end, intact_contact.x_end, &s2);
  std::printf("press: largest |u| %.4e m; pre-cut + contact vs intact: block mean uz %.3e, nodal "
              "u %.3e m; frictionless cut differs by %.3e m; intact + contact differs by %.3e m; "
              "%d paired joints, %d handed over, %d touching contact pairs; interface energy "
              "%.6e J vs intact joint %.6e J; max audit residual %.3e (intact %.3e)\n",
              su, dz / sz, du, du_free, du_contact, paired.paired, paired.handed_over,
              paired.touching, paired.interface, intact.interface, paired.max_rel, intact.max_rel);
  EXPECT_EQ(paired.paired, 2);
  EXPECT_EQ(paired.handed_over, 0);
  EXPECT_EQ(paired.touching + intact_contact.touching, 0);
  EXPECT_LT(dz, 1e-9 * sz);
  EXPECT_LT(du, 1e-9 * su);
  EXPECT_LT(du_contact, 1e-9 * su);
  EXPECT_GT(du_free, 1e3 * du);  // the friction really acts (the cut slips without it)
  EXPECT_NEAR(paired.interface, intact.interface, 1e-5 * intact.external);
  EXPECT_NEAR(paired.max_rel, intact.max_rel, 1e-6);
}

// The block on the fixed base with its interface pre-cut (paired), pressed on by a strong
// gravity (1e4 m/s2), contact on and frictionless, set moving at `speed` [m/s] along axis d.
std::unique_ptr<Simulation> moving_block(int d, double speed) {
  Model m = stack(0.0, true);
  m.gravity[2] = -1e4;
  auto sim = std::make_unique<Simulation>(std::move(m), solver());
  FractureSettings fs = contact_settings(0.0);
  fs.normal_penalty_factor = 1.0;
  sim->enable_fracture(fs, CraterSettings{}, "", true);
  sim->precut_joints(interface_joints(sim->model().topo));
  std::vector<double> v(sim->v().size(), 0.0);
  for (int32_t i = 0; i < sim->model().topo.n_nodes; ++i)
    if (!sim->model().fixed[i]) v[3 * i + d] = speed;
  sim->set_velocities(v);
  return sim;
}

TEST(ContactHandOver, OpenedBrokenJointGoesToContactWithoutAForceJump) {
  // The block (pre-cut interface) is thrown up at 0.1 m/s under a strong gravity (1e4 m/s2,
  // so it lands within the test): its interface joints open, are handed over at the first
  // refresh after opening (both exactly force-free then), and the landing is carried by
  // potential contact. Energy is conserved through the hand-over and the bounce: the audit
  // (joint, contact and gravity work) stays within its 2 %.
  const std::unique_ptr<Simulation> run = moving_block(2, 0.1);
  Simulation& sim = *run;
  int handed_step = -1, touching_steps = 0;
  double slot_at_hand_over = -1.0, max_rel = 0.0, min_uz = 0.0, rebound = 0.0;
  for (int s = 0; s < 1000; ++s) {
    sim.step();
    const Crater& c = *sim.crater();
    double f = 0.0;
    for (double q : c.contact_forces_state()->slots()) f = std::max(f, std::abs(q));
    if (handed_step < 0 && c.handed_over() == 2) {
      handed_step = s;
      slot_at_hand_over = f;
    }
    touching_steps += handed_step >= 0 && f > 0.0;
    min_uz = std::min(min_uz, block_mean(sim, 2));
    if (touching_steps > 0) rebound = std::max(rebound, block_mean(sim, 5));
    if (!sim.audits().empty()) max_rel = std::max(max_rel, sim.audits().back().relative);
  }
  std::printf("opening: handed over at step %d (contact slots %.3e N there), %d steps in "
              "contact, lowest block uz %.3e m, largest rebound vz %.4f m/s, max audit residual "
              "%.3e\n", handed_step, slot_at_hand_over, touching_steps, min_uz, rebound, max_rel);
  EXPECT_EQ(handed_step, 9);  // the first refresh after step 0 (interval 10)
  EXPECT_EQ(slot_at_hand_over, 0.0);
  EXPECT_TRUE(sim.crater()->paired_joints().empty());
  EXPECT_GT(touching_steps, 10);  // it landed on contact
  EXPECT_GT(rebound, 0.01);       // and bounced
  // Through the hand-over the residual stays at round-off (1e-15 measured); the potential
  // contact of the landing (tets only 8x stiffer than the contact spring, edge overlaps,
  // rotation) is not exactly conservative: 0.76 % measured, bounded by the audit's 2 %.
  EXPECT_LT(max_rel, 0.02);
}

TEST(ContactHandOver, CompressedJointSlidWideApartGoesToContact) {
  // The block, pressed onto the base by a strong gravity (1e4 m/s2: the pre-cut interface stays
  // in compression), slides frictionless at 5 m/s. Its paired interface joints never open, so
  // before the wide-gap rule they stayed paired however far the block slid (the node-pair gap
  // measure then describes nothing); now they are handed over to potential contact at the first
  // refresh after a node pair is 0.01 h apart, and the block goes on sliding on contact, the
  // audit (contact work with the handed-over compression energy) within its 2 %.
  const std::unique_ptr<Simulation> run = moving_block(0, 5.0);
  Simulation& sim = *run;
  const double h = sim.model().joint_h[interface_joints(sim.model().topo)[0]];
  double slid_at_hand_over = -1.0, max_rel = 0.0;
  for (int s = 0; s < 4000 && block_mean(sim, 0) < 0.03 * h; ++s) {
    sim.step();
    if (slid_at_hand_over < 0.0 && sim.crater()->handed_over() == 2) slid_at_hand_over = block_mean(sim, 0);
    if (!sim.audits().empty()) max_rel = std::max(max_rel, sim.audits().back().relative);
  }
  std::printf("wide slide: h %.4e m, handed over after sliding %.3e m (0.01 h = %.3e m), block at %.3e m, vx "
              "%.4f m/s, max audit residual %.3e\n", h, slid_at_hand_over, 0.01 * h, block_mean(sim, 0),
              block_mean(sim, 3), max_rel);
  EXPECT_GT(slid_at_hand_over, 0.5 * 0.01 * h);  // not before the gap is wide (a node pair leads the mean)
  EXPECT_LT(slid_at_hand_over, 3.0 * 0.01 * h);  // and within a refresh or so of it
  EXPECT_TRUE(sim.crater()->paired_joints().empty());
  EXPECT_GT(block_mean(sim, 0), 0.029 * h);  // it slid on
  EXPECT_NEAR(block_mean(sim, 3), 5.0, 0.05);  // frictionless: still ~5 m/s
  EXPECT_LT(max_rel, 0.02);
}

// Block on an incline of angle theta [rad] with friction mu for `time` [s]. Paired mode: the
// pre-cut interface closed (joint law + bonded friction); contact mode: lifted 1e-15 m, so
// the joints are open at the first refresh and potential contact carries the block. The
// first kDamped seconds run with mass damping (the block settles on the interface spring
// instead of bouncing on it); the fit and the drift use the undamped rest of the run.
constexpr double kDamped = 20e-6;  // [s], ~4 periods of the block on the interface spring
struct Incline {
  double accel = 0.0;       // fitted block acceleration along the slope [m/s2]
  double drift = 0.0;       // block displacement along the slope after the damped phase [m]
  double max_rel = 0.0;     // largest audit residual
  int32_t handed_over = 0;
};

Incline incline(bool potential, double theta, double mu, double time) {
  Model m = stack(potential ? 1e-15 : 0.0, true);
  m.gravity[0] = kG * std::sin(theta);
  m.gravity[2] = -kG * std::cos(theta);
  Simulation sim(std::move(m), solver());
  FractureSettings fs = contact_settings(mu);
  fs.normal_penalty_factor = 1.0;
  sim.enable_fracture(fs, CraterSettings{}, "", true);
  sim.precut_joints(interface_joints(sim.model().topo));
  // Half of critical for the block (mass rho h^3) on the interface spring k ~ 8 E / h * h^2
  // (joint: p_n / h_j with p_n = 10 E, h_j ~ 1.26 h; contact: ~8 p_c / h with p_c = E).
  sim.set_mass_damping(std::sqrt(8 * kE * kH / (kRho * kH * kH * kH)));
  Incline r;
  std::vector<double> t, vx;
  double x_start = 0.0;
  while (sim.time() < time) {
    sim.step();
    if (sim.time() < kDamped) continue;
    if (t.empty()) {
      sim.set_mass_damping(0.0);
      x_start = block_mean(sim, 0);
    }
    if (t.empty() || sim.step_count() % 10 == 0) {
      t.push_back(sim.time());
      vx.push_back(block_mean(sim, 3));
    }
    if (!sim.audits().empty()) r.max_rel = std::max(r.max_rel, sim.audits().back().relative);
  }
  double st = 0, sv = 0, stt = 0, stv = 0;  // least-squares slope of vx(t)
  const double n = static_cast<double>(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sv += vx[i];
    stt += t[i] * t[i];
    stv += t[i] * vx[i];
  }
  r.accel = (n * stv - st * sv) / (n * stt - st * st);
  r.drift = block_mean(sim, 0) - x_start;
  r.handed_over = sim.crater()->handed_over();
  return r;
}

TEST(ContactIncline, BlockSlidesAtGSinMinusMuCosInBothContactModes) {
  // theta = 30 deg, mu = 0.2: a = g (sin - mu cos) = 3.206 m/s2. Acceptance 1: within 2 %.
  const double th = M_PI / 6, mu = 0.2, expected = kG * (std::sin(th) - mu * std::cos(th));
  for (bool potential : {false, true}) {
    const Incline r = incline(potential, th, mu, 0.1e-3);
    std::printf("incline (%s): a = %.5f m/s2, expected %.5f (%+.3f %%), %d joints handed over, "
                "max audit residual %.3e\n", potential ? "potential contact" : "paired joint",
                r.accel, expected, 100 * (r.accel / expected - 1), r.handed_over, r.max_rel);
    EXPECT_EQ(r.handed_over, potential ? 2 : 0);
    EXPECT_NEAR(r.accel / expected, 1.0, 0.02);
    EXPECT_LT(r.max_rel, 0.02);
  }
}

TEST(ContactIncline, BlockWithTanThetaBelowMuStaysPut) {
  // theta = 20 deg, mu = 0.5 (tan theta = 0.364): sticks. Bound on the drift after the damped
  // phase: 1 % of the frictionless slide 0.5 g sin(theta) t^2 over the same time (5.4e-8 m);
  // the elastic tangential deflection of the interface is ~1e-12 m.
  const double th = M_PI / 9, mu = 0.5, t_end = 0.2e-3;
  const double slide = 0.5 * kG * std::sin(th) * (t_end - kDamped) * (t_end - kDamped);
  for (bool potential : {false, true}) {
    const Incline r = incline(potential, th, mu, t_end);
    std::printf("incline stick (%s): drift %.3e m over %.2e s (frictionless %.3e m), fitted a "
                "%.3e m/s2, max audit residual %.3e\n", potential ? "potential contact" : "paired joint",
                r.drift, t_end - kDamped, slide, r.accel, r.max_rel);
    EXPECT_LT(std::abs(r.drift), 0.01 * slide);
    EXPECT_LT(r.max_rel, 0.02);
  }
}

}  // namespace
}  // namespace jetgroove::fdem
