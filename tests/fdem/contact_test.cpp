// Contact in the solver loop (issue 6, acceptance 2): head-on normal impact of two tets (masses
// 1:2, tets 1000x stiffer than the contact penalty) through Simulation. Without damping:
// momentum conserved to 1e-10 relative, kinetic energy recovered within 3 %, and the energy
// audit (with the contact work term) closing while the bodies touch. With mass damping or
// contact normal damping: the energy lost equals the booked damping dissipation within 1 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fdem/simulation.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kL = 1e-3;  // tet leg [m]

Model two_tets(double gap) {
  TetMesh mesh;
  // A: legs along +x, +y, +z from the origin; B: its mirror image through x = -gap / 2, so the
  // faces x = 0 (A) and x = -gap (B) face each other and the impact is along x.
  mesh.x = {0, 0, 0, kL, 0, 0, 0, kL, 0, 0, 0, kL,
            -gap, 0, 0, -gap - kL, 0, 0, -gap, kL, 0, -gap, 0, kL};
  mesh.tets = {0, 1, 2, 3, 4, 6, 5, 7};  // B reordered: the mirror flips the orientation
  mesh.tet_tag = {0, 0};
  Model m;
  m.topo = build_topology(mesh, {});
  m.laws = {make_tet_law(2500.0, 50e9, 0.25), make_tet_law(5000.0, 50e9, 0.25)};
  m.damping_ratio = {0.0, 0.0};
  m.tet_material = {0, 1};
  finish_model(m);
  return m;
}

double kinetic(const Simulation& s) {
  double e = 0.0;
  for (int32_t i = 0; i < s.model().topo.n_nodes; ++i)
    for (int d = 0; d < 3; ++d) e += 0.5 * s.model().mass[i] * s.v()[3 * i + d] * s.v()[3 * i + d];
  return e;
}

std::array<double, 3> momentum(const Simulation& s) {
  std::array<double, 3> p{0, 0, 0};
  for (int32_t i = 0; i < s.model().topo.n_nodes; ++i)
    for (int d = 0; d < 3; ++d) p[d] += s.model().mass[i] * s.v()[3 * i + d];
  return p;
}

TEST(Contact, TwoBodyNormalImpactConservesMomentumAndRecoversKineticEnergy) {
  const double gap = 1e-5, speed = 1.0;
  SolverSettings ss;
  ss.audit_interval = 10;
  ss.thermo_interval = 1e9;
  Simulation sim(two_tets(gap), ss);
  ASSERT_EQ(sim.model().topo.joint_count(), 0);
  FractureSettings fs;
  fs.normal_penalty_factor = 1e-3;  // p_n = E / 1000: the tets are 1000x stiffer
  fs.tangential_penalty_factor = 1e-3;
  fs.friction = 0.0;
  fs.removal.policy = RemovalPolicy::Free;  // nothing is removed: the region holds everything
  for (int k = 0; k < 3; ++k) {
    fs.removal.region_min[k] = -1.0;
    fs.removal.region_max[k] = 1.0;
  }
  sim.enable_fracture(fs, CraterSettings{}, "", true);
  std::vector<double> v(sim.v().size(), 0.0);
  for (int32_t i = 0; i < sim.model().topo.n_nodes; ++i)
    if (sim.model().topo.x0[3 * i] < -0.5 * gap) v[3 * i] = speed;  // B moves towards A
  sim.set_velocities(v);
  const auto p0 = momentum(sim);
  const double ke0 = kinetic(sim);
  int touching_steps = 0;
  double max_rel = 0.0;
  for (int s = 0; s < 20000; ++s) {
    sim.step();
    const auto* cf = sim.crater()->contact_forces_state();
    double f = 0.0;
    for (double x : cf->slots()) f = std::max(f, std::abs(x));
    touching_steps += f > 0.0;
    if (!sim.audits().empty()) max_rel = std::max(max_rel, sim.audits().back().relative);
  }
  const auto p1 = momentum(sim);
  const double ke1 = kinetic(sim);
  const double dp = std::hypot(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]) / std::abs(p0[0]);
  // Separated after the impact: A moves in +x faster than B.
  double va = 0, vb = 0;
  for (int c = 0; c < 4; ++c) {
    va += 0.25 * sim.v()[3 * sim.model().topo.tet_nodes[c]];
    vb += 0.25 * sim.v()[3 * sim.model().topo.tet_nodes[4 + c]];
  }
  std::printf("impact: %d touching steps, momentum change %.3e relative, KE after / before %.6f, "
              "v_A %.4f v_B %.4f m/s (rigid 1D: %.4f %.4f), max audit residual %.3e\n",
              touching_steps, dp, ke1 / ke0, va, vb, 2 * 2.0 / 3.0 * speed, (2.0 - 1.0) / 3.0 * speed,
              max_rel);
  EXPECT_GT(touching_steps, 50);
  EXPECT_GT(va, vb);  // separating
  EXPECT_LT(dp, 1e-10);
  EXPECT_NEAR(ke1 / ke0, 1.0, 0.03);
  EXPECT_LT(max_rel, 0.02);
}

struct DampedImpact {
  double initial = 0.0, lost = 0.0;  // initial kinetic energy, energy lost at the end [J]
  double booked = 0.0;               // damping dissipation booked [J]
  int touching_steps = 0;
};

// The impact above with mass damping c [1/s] (audit damping term) or contact normal damping
// (ContactTotals damping work); lost = initial - (kinetic + strain + contact stored) after
// the bodies separated, the contact stored energy being 0 then.
DampedImpact damped_impact(double mass_damping, double normal_damping) {
  const double gap = 1e-5, speed = 1.0;
  SolverSettings ss;
  ss.audit_interval = 10;
  ss.thermo_interval = 1e9;
  ss.mass_damping = mass_damping;
  Simulation sim(two_tets(gap), ss);
  FractureSettings fs;
  fs.normal_penalty_factor = 1e-3;
  fs.tangential_penalty_factor = 1e-3;
  fs.friction = 0.0;
  fs.normal_damping = normal_damping;
  fs.removal.policy = RemovalPolicy::Free;
  for (int k = 0; k < 3; ++k) {
    fs.removal.region_min[k] = -1.0;
    fs.removal.region_max[k] = 1.0;
  }
  sim.enable_fracture(fs, CraterSettings{}, "", true);
  std::vector<double> v(sim.v().size(), 0.0);
  for (int32_t i = 0; i < sim.model().topo.n_nodes; ++i)
    if (sim.model().topo.x0[3 * i] < -0.5 * gap) v[3 * i] = speed;
  sim.set_velocities(v);
  DampedImpact r;
  r.initial = kinetic(sim);
  for (int s = 0; s < 20000; ++s) {
    sim.step();
    double f = 0.0;
    for (double x : sim.crater()->contact_forces_state()->slots()) f = std::max(f, std::abs(x));
    r.touching_steps += f > 0.0;
  }
  const EnergyAudit a = sim.audit_now();
  r.lost = r.initial - (a.kinetic + a.elastic);
  r.booked = mass_damping > 0.0 ? a.damping : sim.crater()->contact_damping_dissipated();
  return r;
}

TEST(Contact, DampedImpactLosesExactlyTheBookedDampingDissipation) {
  // Mass damping 500 1/s over the run, and contact normal damping of 3e5 Pa s/m (the bodies
  // still separate): they lose 15 % and 26 % of the kinetic energy, and the loss must equal
  // what the books say within 1 % (acceptance 2): the audit's damping term for mass damping,
  // the contact damping work (ContactTotals, first order in dt) for contact damping. The
  // undamped impact's own energy error (6e-6 of the initial energy) is far below that.
  for (int mode = 0; mode < 2; ++mode) {
    const DampedImpact r = mode == 0 ? damped_impact(500.0, 0.0) : damped_impact(0.0, 3e5);
    std::printf("damped impact (%s): %d touching steps, lost %.6e J of %.6e J, booked %.6e J, "
                "ratio %.6f\n", mode == 0 ? "mass damping" : "contact normal damping",
                r.touching_steps, r.lost, r.initial, r.booked, r.lost / r.booked);
    EXPECT_GT(r.touching_steps, 50);
    EXPECT_GT(r.lost, 0.01 * r.initial);  // the damping really acted
    EXPECT_NEAR(r.lost / r.booked, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace jetgroove::fdem
